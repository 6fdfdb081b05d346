// bl_clamp_dx(x, lo, hi, w): d/dx of bl_clamp: Phi((x - lo) / w) - Phi((x - hi) / w).
// requires: bl_normcdf bl_zscore
T bl_clamp_dx(T x, P lo, P hi, T w) {
    return bl_normcdf(bl_zscore(x - T(lo), w)) - bl_normcdf(bl_zscore(x - T(hi), w));
}

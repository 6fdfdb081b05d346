// bl_max_dx(x, c, w): d/dx of bl_max: Phi((x - c) / w).
// requires: bl_normcdf bl_zscore
T bl_max_dx(T x, P c, T w) {
    return bl_normcdf(bl_zscore(x - T(c), w));
}

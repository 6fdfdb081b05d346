// bl_min_dx(x, c, w): d/dx of bl_min: Phi((c - x) / w).
// requires: bl_normcdf bl_zscore
T bl_min_dx(T x, P c, T w) {
    return bl_normcdf(bl_zscore(T(c) - x, w));
}

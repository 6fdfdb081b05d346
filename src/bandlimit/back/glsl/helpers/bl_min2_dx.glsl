// bl_min2_dx(a, b, w): d/da of bl_min2 at fixed b: Phi((b - a) / w).
// requires: bl_normcdf bl_zscore
T bl_min2_dx(T a, P b, T w) {
    return bl_normcdf(bl_zscore(T(b) - a, w));
}

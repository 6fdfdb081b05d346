// bl_max2_dx(a, b, w): d/da of bl_max2 at fixed b: Phi((a - b) / w).
// requires: bl_normcdf bl_zscore
T bl_max2_dx(T a, P b, T w) {
    return bl_normcdf(bl_zscore(a - T(b), w));
}

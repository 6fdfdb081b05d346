// bl_trunc(x, w): trunc(x) band-limited (Table 1): floor^(x, w) + 1 - step^(0, x, w)
// (trunc = floor + 1 for negative non-integers).
// requires: bl_fract bl_normcdf bl_zscore
T bl_trunc(T x, T w) {
    return x - bl_fract(x, w) + (1.0 - bl_normcdf(bl_zscore(x, w)));
}

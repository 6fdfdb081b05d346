// bl_abs_dx(x, w): d/dx of bl_abs: erf(x / (w sqrt 2)).
// requires: bl_erf bl_zscore
T bl_abs_dx(T x, T w) {
    return bl_erf(0.70710678119 * bl_zscore(x, w));
}

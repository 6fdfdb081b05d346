// bl_sign(x, w): sign(x) band-limited: erf(x / (w sqrt 2)).
// requires: bl_erf bl_zscore
T bl_sign(T x, T w) {
    return bl_erf(0.70710678119 * bl_zscore(x, w));
}

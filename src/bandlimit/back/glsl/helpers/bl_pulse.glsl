// bl_pulse(a, b, x, w): pulse(a, b, x) = step(a, x) - step(b, x) band-limited:
// Phi((x - a) / w) - Phi((x - b) / w).
// requires: bl_normcdf bl_zscore
T bl_pulse(P a, P b, T x, T w) {
    return bl_normcdf(bl_zscore(x - T(a), w)) - bl_normcdf(bl_zscore(x - T(b), w));
}

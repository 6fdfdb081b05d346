// bl_pulse(a, b, x, w): pulse(a, b, x) = step(a, x) - step(b, x) band-limited:
// Phi((x - a) / w) - Phi((x - b) / w), on one 1/w.
// requires: bl_cdf
T bl_pulse(P a, P b, T x, T w) {
    T iw = 1.0 / max(w, T(1e-30));
    return bl_cdf(clamp((x - T(a)) * iw, -30.0, 30.0)) - bl_cdf(clamp((x - T(b)) * iw, -30.0, 30.0));
}

// bl_exp(x, w): exp(x) band-limited: e^(x + w^2/2), the mean of a log-normal. The exponent is
// capped at 80 (e^80 ~ 5.5e34) so that huge footprints stay finite in float32.
T bl_exp(T x, T w) {
    return exp(min(x + 0.5 * w * w, 80.0));
}

// bl_exp(x, w): exp(x) band-limited: e^(x + v^2/2), the mean of a log-normal, v = min(w, 2).
// The factor e^(w^2/2) is carried by arguments near x + w^2, w standard deviations out: past
// w = 2 that is the kernel's tail, where a shader's argument is no longer the affine one the
// footprint assumes (it is clamped or bounded: exp(clamp(x, -3, 3)) at a wide footprint would
// get e^(w^2/2) for a mean that is at most e^3). So the width is capped at 2: bl_exp <= e^2
// exp(x), finite wherever exp(x) is; the exponent is also capped at 80 (e^80 ~ 5.5e34).
T bl_exp(T x, T w) {
    T v = min(w, T(2.0));
    return exp(min(x + 0.5 * v * v, T(80.0)));
}

// bl_step_cheap(edge, x, w): step(edge, x) under the Epanechnikov kernel of standard deviation
// w: smoothstep(-a, a, x - edge) with a = sqrt(5) w (the kernel 3/(4a) (1 - (t/a)^2) is
// smoothstep's slope, variance a^2 / 5). One built-in, no exp; within 0.032 of Phi((x - edge)
// / w); the error-cost search's cheap form.
T bl_step_cheap(P edge, T x, T w) {
    T a = max(2.2360679775 * w, T(1e-30));
    return smoothstep(-a, a, x - T(edge));
}

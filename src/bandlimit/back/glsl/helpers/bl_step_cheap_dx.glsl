// bl_step_cheap_dx(edge, x, w): d/dx of bl_step_cheap: the kernel 3/(4a) (1 - s^2), s = d / a
// clamped to [-1, 1].
T bl_step_cheap_dx(P edge, T x, T w) {
    T a = max(2.2360679775 * w, T(1e-30));
    T s = clamp((x - T(edge)) / a, -1.0, 1.0);
    return 0.75 * (1.0 - s * s) / a;
}

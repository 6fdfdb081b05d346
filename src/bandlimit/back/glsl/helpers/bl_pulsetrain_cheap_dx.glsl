// bl_pulsetrain_cheap_dx(x, c, w): d/dx of bl_pulsetrain_cheap: (P(u + h) - P(u - h)) / (2h),
// the pulse's values at the box's ends over its width.
T bl_pulsetrain_cheap_dx(T x, P c, T w) {
    T cc = clamp(T(c), 0.0, 1.0);
    T u = fract(x);
    T h = clamp(1.73205080757 * w, 1e-3, 0.5);
    T hi = 1.0 - step(cc, fract(u + h));
    T lo = 1.0 - step(cc, fract(u - h));
    return (hi - lo) * (0.5 / h);
}

// bl_smoothstep_fract_cheap_dx(x, a, b, w): d/dx of bl_smoothstep_fract_cheap: the rise's
// values at the box's ends over its width, (g(u + h) - g(u - h)) / (2h).
T bl_smoothstep_fract_cheap_dx(T x, P a, P b, T w) {
    T u = fract(x);
    T h = clamp(1.73205080757 * w, 1e-3, 0.5);
    T g = smoothstep(T(a), T(b), fract(u + h)) - smoothstep(T(a), T(b), fract(u - h));
    return g * (0.5 / h);
}

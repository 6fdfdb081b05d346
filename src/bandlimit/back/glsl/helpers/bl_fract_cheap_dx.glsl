// bl_fract_cheap_dx(x, w): d/dx of bl_fract_cheap: 1 - (jumps inside the box) / (box width).
T bl_fract_cheap_dx(T x, T w) {
    T u = fract(x);
    T h = clamp(1.73205080757 * w, 1e-30, 0.5);
    return 1.0 - (floor(u + h) - floor(u - h)) * (0.5 / h);
}

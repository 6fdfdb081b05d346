// bl_fract_box_dx(x, w): d/dx of bl_fract_box: 1 - (jumps inside the box) / (box width).
T bl_fract_box_dx(T x, T w) {
    T u = x - floor(x + 0.5);
    T h = 1.73205080757 * w;
    T hs = max(h, T(1e-30));
    T inside = 1.0 - step(h, abs(u));
    T narrow = 1.0 - inside / (2.0 * hs);
    T wide = 1.0 - (floor(u + hs) - floor(u - hs)) / (2.0 * hs);
    return mix(wide, narrow, BT(step(h, T(0.5))));
}

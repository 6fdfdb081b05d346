// bl_fract_tent_dx(x, w): d/dx of bl_fract_tent: the second difference of the first integral
// (floor(y) + fract(y)^2) / 2 over h^2; 1 - tent(u / h) / h for h <= 1/2.
// requires: bl_zscore
T bl_fract_tent_f1(T y) {
    T f = fract(y);
    return 0.5 * (floor(y) + f * f);
}

T bl_fract_tent_dx(T x, T w) {
    T u = x - floor(x + 0.5);
    T h = 2.44948974278 * w;
    T narrow = 1.0 - max(1.0 - abs(bl_zscore(u, h)), 0.0) / max(h, T(1e-30));
    T hs = clamp(h, 0.5, 1e4);
    T wide = (bl_fract_tent_f1(u + hs) - 2.0 * bl_fract_tent_f1(u) + bl_fract_tent_f1(u - hs)) / (hs * hs);
    wide = mix(wide, T(0.0), BT(step(1e4, h)));
    return mix(wide, narrow, BT(step(h, T(0.5))));
}

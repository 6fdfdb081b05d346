// bl_fract_tent(x, w): the paper's fract3, fract averaged over a tent of half-width sqrt(6) w
// (the same variance as the Gaussian): the second difference of its second integral
// (3y^2 + 2f^3 - 3f^2 + f - y) / 12, f = fract(y) (Table 1). For half-width h <= 1/2,
// u + 1 - T(u / h) with T the tent's CDF (no cancellation as h -> 0); beyond h = 1e4 the
// ripple is < 1e-9 and the mean 1/2 is returned (h^2 would overflow float32 eventually).
// requires: bl_zscore
T bl_fract_tent_f2(T y) {
    T f = fract(y);
    return (3.0 * y * y + f * (2.0 * f * f - 3.0 * f + 1.0) - y) / 12.0;
}

T bl_fract_tent(T x, T w) {
    T u = x - floor(x + 0.5);
    T h = 2.44948974278 * w;
    T s = clamp(bl_zscore(u, h), -1.0, 1.0);
    T cdf = mix(1.0 - 0.5 * (1.0 - s) * (1.0 - s), 0.5 * (1.0 + s) * (1.0 + s), BT(step(s, T(0.0))));
    T narrow = u + 1.0 - cdf;
    T hs = clamp(h, 0.5, 1e4);
    T wide = (bl_fract_tent_f2(u + hs) - 2.0 * bl_fract_tent_f2(u) + bl_fract_tent_f2(u - hs)) / (hs * hs);
    wide = mix(wide, T(0.5), BT(step(1e4, h)));
    return mix(wide, narrow, BT(step(h, T(0.5))));
}

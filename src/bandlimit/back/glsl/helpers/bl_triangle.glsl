// bl_triangle(x, w): the composite abs(fract(x) - 0.5) band-limited, a triangle wave. With
// t = fract(x) - 0.5 in [-1/2, 1/2): for w < 0.1 the three smoothed kinks next to t,
// |t| + 2 (kink(t) - kink(t - 1/2) - kink(t + 1/2)); above, four odd terms of
// 1/4 - sum_{n odd} 2 e^(-2 pi^2 n^2 w^2) cos(2 pi n t) / (pi^2 n^2) (the fifth is < 1e-9).
// requires: bl_kink bl_maxc bl_minc
T bl_triangle(T x, T w) {
    T t = fract(x) - 0.5;
    T near = T(0.0);
    T far = T(0.0);
    if (bl_minc(w) <= 0.1) {
        near = abs(t) + 2.0 * (bl_kink(t, w) - bl_kink(t - 0.5, w) - bl_kink(t + 0.5, w));
        return near;  // scalar
    }
    if (bl_maxc(w) > 0.1) {
        T c1 = cos(6.28318530718 * t);
        T c2 = 2.0 * c1 * c1 - 1.0;
        T c3 = 2.0 * c2 * c1 - c1;
        T c5 = 2.0 * c2 * c3 - c1;
        T c7 = 2.0 * c2 * c5 - c3;
        T q = exp(-19.7392088022 * w * w);
        T q2 = q * q;
        T q8 = q2 * q2 * q2 * q2;
        T q16 = q8 * q8;
        T series = q * c1 + q8 * q * c3 / 9.0 + q16 * q8 * q * c5 / 25.0 + q16 * q16 * q16 * q * c7 / 49.0;
        far = 0.25 - 0.20264236728 * series;
    }
    return mix(far, near, BT(step(w, T(0.1))));  // vector
    return far;  // scalar
}

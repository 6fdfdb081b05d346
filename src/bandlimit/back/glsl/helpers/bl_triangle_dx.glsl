// bl_triangle_dx(x, w): d/dx of bl_triangle: erf terms of the three kinks below w = 0.1,
// sum_{n odd} 4 e^(-2 pi^2 n^2 w^2) sin(2 pi n t) / (pi n) above.
// requires: bl_erf bl_maxc bl_minc bl_zscore
T bl_triangle_dx(T x, T w) {
    T t = fract(x) - 0.5;
    T near = T(0.0);
    T far = T(0.0);
    if (bl_minc(w) <= 0.1) {
        near = bl_erf(0.70710678119 * bl_zscore(t, w)) - bl_erf(0.70710678119 * bl_zscore(t - 0.5, w))
            - bl_erf(0.70710678119 * bl_zscore(t + 0.5, w));
        return near;  // scalar
    }
    if (bl_maxc(w) > 0.1) {
        T s1 = sin(6.28318530718 * t);
        T c1 = cos(6.28318530718 * t);
        T c2 = 2.0 * c1 * c1 - 1.0;
        T s3 = 2.0 * c2 * s1 + s1;
        T s5 = 2.0 * c2 * s3 - s1;
        T s7 = 2.0 * c2 * s5 - s3;
        T q = exp(-19.7392088022 * w * w);
        T q2 = q * q;
        T q8 = q2 * q2 * q2 * q2;
        T q16 = q8 * q8;
        T series = q * s1 + q8 * q * s3 / 3.0 + q16 * q8 * q * s5 / 5.0 + q16 * q16 * q16 * q * s7 / 7.0;
        far = 1.27323954474 * series;
    }
    return mix(far, near, BT(step(w, T(0.1))));  // vector
    return far;  // scalar
}

// bl_fract_pow4(x, w): the composite fract(x)^4 band-limited (a moment of fract for the variance
// model). For X ~ N(u, w^2), u = x - round(x) in [-1/2, 1/2), and X in [-2, 2):
// fract(X)^4 = X^4 - [X >= 1] D(X - 1) + [X < 0] D(X) + [X < -1] D(X + 1),
// D(y) = 4y^3 + 6y^2 + 4y + 1, so for w <= 0.27 it is E[X^4] = u^4 + 6 u^2 w^2 + 3 w^4 plus
// truncated moments T_j = E[V^j; V >= 0] of V ~ N(m, w^2) at each jump (as in bl_fract_cube);
// above, three terms of 1/5 + sum_n e^(-2 pi^2 n^2 w^2) (A_n cos + B_n sin)(2 pi n u),
// (A_n, B_n) = 2 (Re, -Im) of the integral of t^4 e^(-2 pi i n t) over [0, 1].
// requires: bl_maxc bl_minc bl_normcdf bl_normpdf bl_zscore
T bl_fract_pow4(T x, T w) {
    T u = x - floor(x + 0.5);
    T near = T(0.0);
    T far = T(0.0);
    if (bl_minc(w) <= 0.27) {
        T w2 = w * w;
        T u2 = u * u;
        near = u2 * u2 + w2 * (6.0 * u2 + 3.0 * w2);
        for (int i = -1; i <= 1; ++i) {
            float g = i <= 0 ? 1.0 : -1.0;  // +1 below a rising jump, -1 above the falling one
            T m = g * (float(i) - u);
            T z = bl_zscore(m, w);
            T t0 = bl_normcdf(z);
            T t1 = m * t0 + w * bl_normpdf(z);
            T t2 = m * t1 + w2 * t0;
            T t3 = m * t2 + 2.0 * w2 * t1;
            near += g * (6.0 * t2 + t0) - 4.0 * (t3 + t1);  // g E[D(-g V); V >= 0]
        }
    }
    if (bl_maxc(w) > 0.27) {
        T s1 = sin(6.28318530718 * u);
        T c1 = cos(6.28318530718 * u);
        T s2 = 2.0 * s1 * c1;
        T c2 = 2.0 * c1 * c1 - 1.0;
        T s3 = s2 * c1 + c2 * s1;
        T c3 = c2 * c1 - s2 * s1;
        T q = exp(-19.7392088022 * w * w);
        T q4 = q * q * q * q;
        T q9 = q4 * q4 * q;
        far = 0.2 + q * (0.17184442052 * c1 - 0.22155528288 * s1)
            + q4 * (0.04873572015 * c2 - 0.14706061768 * s2)
            + q9 * (0.02213559702 * c3 - 0.10251979157 * s3);
    }
    return mix(far, near, BT(step(w, T(0.27))));
}

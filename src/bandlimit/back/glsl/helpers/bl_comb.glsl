// bl_comb(x, w): the smoothed Dirac comb sum_k N(x - k; w^2) = 1 + 2 sum_n e^(-2 pi^2 n^2 w^2)
// cos(2 pi n x), the slope of band-limited floor; split at w = 0.18 as bl_fract.
// requires: bl_density bl_maxc bl_minc
T bl_comb(T x, T w) {
    T u = fract(x);
    T near = T(0.0);
    T far = T(0.0);
    if (bl_minc(w) <= 0.18) {
        near = bl_density(u, w) + bl_density(u - 1.0, w);
    }
    if (bl_maxc(w) > 0.18) {
        T c1 = cos(6.28318530718 * u);
        T c2 = 2.0 * c1 * c1 - 1.0;
        T c3 = 2.0 * c2 * c1 - c1;
        T c4 = 2.0 * c2 * c2 - 1.0;
        T q = exp(-19.7392088022 * w * w);
        T q4 = q * q * q * q;
        T q8 = q4 * q4;
        far = 1.0 + 2.0 * (q * c1 + q4 * c2 + q8 * q * c3 + q8 * q8 * c4);
    }
    return mix(far, near, BT(step(w, T(0.18))));
}

// bl_comb_far(u, w): the smoothed Dirac comb for w > 0.18: 1 + 2 sum_n e^(-2 pi^2 n^2 w^2)
// cos(2 pi n u), four terms (with bl_fract_far's cos and exp where both are computed).
T bl_comb_far(T u, T w) {
    T c1 = cos(6.28318530718 * u);
    T c2 = 2.0 * c1 * c1 - 1.0;
    T c3 = 2.0 * c2 * c1 - c1;
    T c4 = 2.0 * c2 * c2 - 1.0;
    T q = exp(-19.7392088022 * w * w);
    T q4 = q * q * q * q;
    T q8 = q4 * q4;
    return 1.0 + 2.0 * (q * c1 + q4 * c2 + q8 * q * c3 + q8 * q8 * c4);
}

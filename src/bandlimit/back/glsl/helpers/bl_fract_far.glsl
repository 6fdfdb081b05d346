// bl_fract_far(u, w): the exact Gaussian fract for w > 0.18 (the large-w regime of bl_fract):
// four terms of the Fourier series of Table 1, 1/2 - sum_n e^(-2 pi^2 n^2 w^2) sin(2 pi n u) /
// (pi n) (the fifth is < 1e-8); the harmonics by the angle-sum identities (one sin, one cos).
T bl_fract_far(T u, T w) {
    T s1 = sin(6.28318530718 * u);
    T c1 = cos(6.28318530718 * u);
    T s2 = 2.0 * s1 * c1;
    T c2 = 2.0 * c1 * c1 - 1.0;
    T s3 = s2 * c1 + c2 * s1;
    T s4 = 2.0 * s2 * c2;
    T q = exp(-19.7392088022 * w * w);
    T q4 = q * q * q * q;
    T q8 = q4 * q4;
    T series = q * s1 + q4 * s2 / 2.0 + q8 * q * s3 / 3.0 + q8 * q8 * s4 / 4.0;
    return 0.5 - 0.31830988618 * series;
}

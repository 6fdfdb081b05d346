// bl_fract(x, w): fract(x) band-limited with the exact Gaussian, the default variant. The
// theta-function series converges fast on one side of w = 0.18 or the other: below, the two
// smoothed jumps next to u = fract(x) (u + 1 - Phi(u / w) - Phi((u - 1) / w); the next jumps
// are > 5.5 w away); above, four terms of the Fourier series of Table 1 (the fifth is < 1e-8).
// Each form is computed only when some component needs it (w is coherent across pixels).
// requires: bl_maxc bl_minc bl_normcdf bl_zscore
T bl_fract(T x, T w) {
    T u = fract(x);
    T near = T(0.0);
    T far = T(0.0);
    if (bl_minc(w) <= 0.18) {
        near = u + 1.0 - bl_normcdf(bl_zscore(u, w)) - bl_normcdf(bl_zscore(u - 1.0, w));
    }
    if (bl_maxc(w) > 0.18) {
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
        far = 0.5 - 0.31830988618 * series;
    }
    return mix(far, near, BT(step(w, T(0.18))));
}

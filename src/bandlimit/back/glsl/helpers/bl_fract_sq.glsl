// bl_fract_sq(x, w): the composite fract(x)^2 band-limited. fract^2 = B + fract - 1/6 with
// B = fract^2 - fract + 1/6 continuous (kinks at the integers); near the centred u in
// [-1/2, 1/2) that gives u^2 + w^2 + (u - |u|) + 2 - sum_m (2 kink(u - m) + Phi((u - m) / w)),
// m = -1, 0, 1, for w < 0.27; above, three terms of
// 1/3 + sum_n e^(-2 pi^2 n^2 w^2) (cos(2 pi n u) / (pi^2 n^2) - sin(2 pi n u) / (pi n)).
// requires: bl_maxc bl_minc bl_normcdf bl_normpdf bl_zscore
T bl_fract_sq(T x, T w) {
    T u = x - floor(x + 0.5);
    T near = T(0.0);
    T far = T(0.0);
    if (bl_minc(w) <= 0.27) {
        near = u * u + w * w + (u - abs(u)) + 2.0;
        for (int i = -1; i <= 1; ++i) {
            T y = u - float(i);
            T z = bl_zscore(y, w);
            T tail = bl_normcdf(-abs(z));  // one erfc gives both the kink and the step
            T cdf = mix(tail, 1.0 - tail, BT(step(0.0, z)));
            near -= 2.0 * (w * bl_normpdf(z) - abs(y) * tail) + cdf;
        }
        return near;  // scalar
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
        far = 1.0 / 3.0 + q * (0.10132118364 * c1 - 0.31830988618 * s1)
            + q4 * (0.02533029591 * c2 - 0.15915494309 * s2)
            + q9 * (0.01125790929 * c3 - 0.10610329539 * s3);
    }
    return mix(far, near, BT(step(w, T(0.27))));  // vector
    return far;  // scalar
}

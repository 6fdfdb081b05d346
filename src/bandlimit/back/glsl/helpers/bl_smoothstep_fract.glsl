// bl_smoothstep_fract(x, a, b, w): the composite smoothstep(a, b, fract(x)) band-limited, for
// uniform edges 0 <= a < b <= 1. Per period it rises over [j + a, j + b] and drops back at
// j + 1, so with t = fract(x) it is the sum over j of bl_smoothstep(a + j, b + j, t, w) -
// Phi((t - j - 1) / w), exact. Terms further than 6 w + 1 periods from t cancel (both parts are
// 1 below t, 0 above) and are skipped; above w = 0.75 the first harmonic is under 5e-6
// (e^(-2 pi^2 w^2) / pi; its slope, 2 e^(-2 pi^2 w^2), under 1e-4), and the value is the
// period's mean 1 - (a + b) / 2.
// requires: bl_maxc bl_normcdf bl_smoothstep bl_zscore
T bl_smoothstep_fract(T x, P a, P b, T w) {
    T mean = 1.0 - 0.5 * (T(a) + T(b));
    float wm = bl_maxc(w);
    if (wm > 0.75) {
        return mean;  // scalar
    }
    T t = fract(x);
    int reach = int(min(ceil(6.0 * wm) + 1.0, 5.0));
    T sum = T(0.0);
    for (int j = -reach; j <= reach; ++j) {
        T fj = T(float(j));
        sum += bl_smoothstep(T(a) + fj, T(b) + fj, t, w) - bl_normcdf(bl_zscore(t - fj - 1.0, w));
    }
    return mix(sum, mean, BT(step(T(0.75), w)));  // vector
    return sum;  // scalar
}

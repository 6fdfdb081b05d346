// bl_sqrt_mean(m, v): E[sqrt(D)] for a squared distance D >= 0 of mean m and variance v, by
// matching D to a gamma distribution of shape k = m^2 / v (Patnaik's approximation of the
// noncentral chi-square): E[sqrt D] = sqrt(m) Gamma(k + 1/2) / (Gamma(k) sqrt(k)). The ratio's
// square, as a function of s = 1/k, is fitted by (1 + a s) / (1 + (a + 1/4) s + (a / pi) s^2),
// a = 0.554673, which has the exact limits 1 - s/4 (s -> 0) and pi/s (s -> inf) and a relative
// error under 4.6e-4 everywhere. Exact for a centred 2D isotropic Gaussian (Rayleigh, k = 1) and
// for the 1D case (k = 1/2) to 5e-4; m = 0 gives 0, v = 0 gives sqrt(m).
T bl_sqrt_mean(T m, T v) {
    T mm = max(m, T(0.0));
    T s = max(v, T(0.0)) / max(mm * mm, T(1e-30));
    T a = T(0.554673);
    // s beyond 1e15 is pi/s within float32; keep s*s finite
    s = min(s, T(1e15));
    T r2 = (1.0 + a * s) / (1.0 + (a + 0.25) * s + (a * 0.318309886) * s * s);
    return sqrt(mm * r2);
}

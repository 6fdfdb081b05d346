// bl_powp(x, p, w): pow(max(x, 0), p) band-limited for a constant 0 < p < 2: the mass
// Phi(x / w) above 0 times a log-normal matched to the conditional mean m1 = x + w lam and
// second moment R m1^2 of X there, lam = phi(z) / Phi(z) the inverse Mills ratio:
// Phi(x / w) m1^p R^(p (p - 1) / 2). Within 3e-2 (relative above 1) of the exact Gaussian
// average; exact for w = 0 and p = 1. z is clamped to [-3, 1e6]: below -3 the conditional
// moments' ratios cancel in float32 and the mass Phi(z) < 1.4e-3 carries the value.
// requires: bl_normcdf bl_normpdf bl_zscore
T bl_powp(T x, P p, T w) {
    T ws = max(w, T(1e-30));
    T z = clamp(x / ws, -3.0, 1e6);
    T lam = bl_normpdf(z) / bl_normcdf(z);
    T u = z + lam;
    T ratio = max(1.0 + (1.0 - lam * u) / (u * u), T(1.0));
    T m1 = max(max(x, -3.0 * ws) + ws * lam, T(0.0));
    T e = 0.5 * T(p) * (T(p) - 1.0);
    return bl_normcdf(bl_zscore(x, w)) * pow(m1, T(p)) * pow(ratio, e);
}

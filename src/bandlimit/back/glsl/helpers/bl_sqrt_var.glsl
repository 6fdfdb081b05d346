// bl_sqrt_var(m, v): Var sqrt(D) = m - E[sqrt D]^2 = m (1 - r^2) for the gamma match of
// bl_sqrt_mean, written (s/4 + (a/pi) s^2) / (1 + (a + 1/4) s + (a/pi) s^2) so that nothing
// cancels: for a narrow D (s -> 0) it is the delta method's v / 4m, where m - bl_sqrt_mean^2
// would be the fit's error (relative 1e-3 of m) rather than the variance.
T bl_sqrt_var(T m, T v) {
    T mm = max(m, T(0.0));
    T s = min(max(v, T(0.0)) / max(mm * mm, T(1e-30)), T(1e15));
    T c = T(0.554673 * 0.318309886);
    return mm * (s * (0.25 + c * s)) / (1.0 + (0.554673 + 0.25) * s + c * s * s);
}

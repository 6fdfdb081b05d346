// bl_fract_cheap(x, w): fract averaged over a box of half-width h = min(sqrt(3) w, 1/2) (the
// Gaussian's variance, capped at half a period: wider, every harmonic averages away), no exp
// and one regime: of u = fract(x), n = floor(u + h) and the jumps inside J = n - floor(u - h),
// a + J (1/2 + (1 - J - 2a) / (4h)) with a = u - n, free of cancellation at any h. Within 0.061
// of the exact Gaussian fract; the error-cost search's cheap form.
T bl_fract_cheap(T x, T w) {
    T u = fract(x);
    T h = clamp(1.73205080757 * w, 1e-30, 0.5);
    T n = floor(u + h);
    T j = n - floor(u - h);
    T a = u - n;
    return a + j * (0.5 + (1.0 - j - 2.0 * a) * (0.25 / h));
}

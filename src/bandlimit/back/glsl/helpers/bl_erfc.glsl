// bl_erfc(x): the complementary error function, float32-accurate on all reals.
// Numerical Recipes' Chebyshev fit (Press et al., "erfcc", section 6.2): relative error < 1.2e-7
// for x >= 0, so tails keep their relative accuracy; erfc(-x) = 2 - erfc(x).
T bl_erfc(T x) {
    T z = abs(x);
    T t = 1.0 / (1.0 + 0.5 * z);
    T p = -1.26551223 + t * (1.00002368 + t * (0.37409196 + t * (0.09678418
        + t * (-0.18628806 + t * (0.27886807 + t * (-1.13520398 + t * (1.48851587
        + t * (-0.82215223 + t * 0.17087277))))))));
    T r = t * exp(p - z * z);
    return mix(r, 2.0 - r, BT(step(0.0, -x)));
}

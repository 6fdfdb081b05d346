// bl_smoothstep_dx(e0, e1, x, w): d/dx of bl_smoothstep: E[6 t (1 - t)] over the window,
// divided by e1 - e0; the wide form differentiates the step-plus-corrections series.
// requires: bl_density bl_maxc bl_minc bl_normcdf bl_normpdf bl_zscore
T bl_smoothstep_dx(P e0, P e1, T x, T w) {
    T a0 = T(e0);
    T d = T(e1) - a0;
    T sgn = 2.0 * step(0.0, d) - 1.0;
    T ad = max(abs(d), T(1e-30));
    T s = w / ad;
    T exact = T(0.0);
    T wide = T(0.0);
    if (bl_minc(s) < 3.0) {
        T m = clamp(sgn * (x - a0) / ad, -1e3, 1e3);
        T se = min(s, T(4.0));
        T al = bl_zscore(-m, se);
        T be = bl_zscore(1.0 - m, se);
        T pa = bl_normpdf(al);
        T pb = bl_normpdf(be);
        // both edges on one side: the difference of two tails, not of two values near 1
        T m0 = mix(bl_normcdf(be) - bl_normcdf(al), bl_normcdf(-al) - bl_normcdf(-be), BT(step(0.0, al)));
        T m1 = pa - pb;
        T m2 = m0 + al * pa - be * pb;
        T ey1 = m * m0 + se * m1;
        T ey2 = m * m * m0 + 2.0 * m * se * m1 + se * se * m2;
        exact = 6.0 * (ey1 - ey2) * sgn / ad;
        return exact;  // scalar
    }
    if (bl_maxc(s) >= 3.0) {
        T c = 0.5 * (a0 + T(e1));
        T z = bl_zscore(sgn * (x - c), w);
        T r = min(ad / max(w, T(1e-30)), T(1.0));
        T r2 = r * r;
        T z2 = z * z;
        T series = 1.0 + r2 * ((z2 - 1.0) * 0.025 + r2 * ((z2 * z2 - 6.0 * z2 + 3.0) * 2.2321429e-4
            + r2 * (z2 * z2 * z2 - 15.0 * z2 * z2 + 45.0 * z2 - 15.0) * 1.0333995e-6));
        wide = sgn * bl_density(x - c, w) * series;
    }
    return mix(exact, wide, BT(step(3.0, s)));  // vector
    return wide;  // scalar
}

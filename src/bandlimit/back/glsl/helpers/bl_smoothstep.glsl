// bl_smoothstep(e0, e1, x, w): smoothstep(e0, e1, x) band-limited for uniform edges. With
// t = (x - e0) / (e1 - e0) ~ N(m, s^2), s = w / |e1 - e0|: P(t >= 1) plus 3 E[t^2] - 2 E[t^3]
// over t in [0, 1) from the truncated normal moments M0..M3 (exact). Where s >= 3 those
// moments cancel in float32; there a centred step plus its odd-moment corrections
// (mu1 = -1/40, mu3 = -3/2240, mu5 = -1/8064 of smoothstep minus the step) is used.
// requires: bl_maxc bl_minc bl_normcdf bl_normpdf bl_zscore
T bl_smoothstep(P e0, P e1, T x, T w) {
    T a0 = T(e0);
    T d = T(e1) - a0;
    T sgn = 2.0 * step(0.0, d) - 1.0;
    T ad = max(abs(d), T(1e-30));
    T s = w / ad;
    T exact = T(0.0);
    T wide = T(0.0);
    if (bl_minc(s) < 3.0) {
        // exact: truncated moments of the window [0, 1)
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
        T m3 = (al * al + 2.0) * pa - (be * be + 2.0) * pb;
        T ey2 = m * m * m0 + 2.0 * m * se * m1 + se * se * m2;
        T ey3 = m * m * m * m0 + 3.0 * m * m * se * m1 + 3.0 * m * se * se * m2 + se * se * se * m3;
        exact = bl_normcdf(-be) + 3.0 * ey2 - 2.0 * ey3;
        return exact;  // scalar
    }
    if (bl_maxc(s) >= 3.0) {
        // wide: a centred step and its moment corrections, r2 = 1 / s^2
        T z = bl_zscore(sgn * (x - 0.5 * (a0 + T(e1))), w);
        T r = min(ad / max(w, T(1e-30)), T(1.0));
        T r2 = r * r;
        T z2 = z * z;
        wide = bl_normcdf(z) + bl_normpdf(z) * z * r2 * (-0.025 + r2 * ((z2 - 3.0) * -2.2321429e-4
            + r2 * (z2 * z2 - 10.0 * z2 + 15.0) * -1.0333995e-6));
    }
    return mix(exact, wide, BT(step(3.0, s)));  // vector
    return wide;  // scalar
}

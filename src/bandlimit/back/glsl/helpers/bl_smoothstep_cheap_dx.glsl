// bl_smoothstep_cheap_dx(e0, e1, x, w): d/dx of bl_smoothstep_cheap: the mean of the slope
// 6t(1 - t) over the box's uncut part, 6 (c - c^2 - q^2 / 3) L / 2r, over e1 - e0.
T bl_smoothstep_cheap_dx(P e0, P e1, T x, T w) {
    T d = T(e1) - T(e0);
    T ad = max(abs(d), T(1e-30));
    T sd = (2.0 * step(0.0, d) - 1.0) * ad;  // e1 - e0, kept off 0
    T t = (x - T(e0)) / sd;
    T r = max(1.73205080757 * w / ad, T(1e-30));
    T lo = clamp(r - t, T(0.0), 2.0 * r);
    T hi = clamp(t + r - 1.0, T(0.0), 2.0 * r);
    T len = max(2.0 * r - lo - hi, T(0.0));
    T c = t + 0.5 * (lo - hi);
    T q = 0.5 * len;
    return 6.0 * (c * (1.0 - c) - q * q / 3.0) * len * (0.5 / r) / sd;
}

// bl_smoothstep_cheap(e0, e1, x, w): smoothstep(e0, e1, x) averaged over a box of standard
// deviation w. In t = (x - e0) / (e1 - e0) the box is [t - r, t + r], r = sqrt(3) w / |e1 - e0|;
// lo and hi are its parts below 0 and above 1, and the rest (length L, exactly 2r where
// nothing is cut; centre c, half-width q) holds 3t^2 - 2t^3, whose mean there is
// c^2 (3 - 2c) + q^2 (1 - 2c): (L mean + hi) / 2r, a mean of a polynomial rather than a
// difference of its integral, so float32 loses nothing as the box narrows. No exp, no branch;
// the error-cost search's cheap form.
T bl_smoothstep_cheap(P e0, P e1, T x, T w) {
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
    return (len * (c * c * (3.0 - 2.0 * c) + q * q * (1.0 - 2.0 * c)) + hi) * (0.5 / r);
}

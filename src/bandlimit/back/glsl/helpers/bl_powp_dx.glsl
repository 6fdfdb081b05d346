// bl_powp_dx(x, p, w): d/dx of bl_powp, term by term (the mass, the conditional mean and the
// moment ratio each move with z = x / w inside the clamp; lam' = -lam (z + lam)).
// requires: bl_normcdf bl_normpdf bl_zscore
T bl_powp_dx(T x, P p, T w) {
    T ws = max(w, T(1e-30));
    T z = clamp(x / ws, -3.0, 1e6);
    T lam = bl_normpdf(z) / bl_normcdf(z);
    T u = z + lam;
    T q = 1.0 - lam * u;
    T ratio = max(1.0 + q / (u * u), T(1.0));
    T m1 = max(max(x, -3.0 * ws) + ws * lam, T(0.0));
    T pp = T(p);
    T e = 0.5 * pp * (pp - 1.0);
    T du = q;
    T dq = lam * u * u - lam + lam * lam * u;
    T inside = step(-3.0 * ws, x) * (1.0 - step(1e6 * ws, x));
    T dm1 = mix(step(1e6 * ws, x), du, inside);
    T dr = inside * (dq * u - 2.0 * q * du) / (u * u * u) / ws;
    T zr = bl_zscore(x, w);
    T mass = bl_normcdf(zr);
    T dmass = (1.0 - step(30.0, abs(zr))) * bl_normpdf(zr) / ws;
    T pr = pow(ratio, e);
    T core = pow(m1, pp) * pr;
    return dmass * core + mass * pp * pow(max(m1, T(1e-30)), pp - 1.0) * dm1 * pr
        + mass * core * e * dr / ratio;
}

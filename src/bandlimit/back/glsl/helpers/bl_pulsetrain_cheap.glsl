// bl_pulsetrain_cheap(x, c, w): step(fract(x), c) averaged over a box of half-width
// h = clamp(sqrt(3) w, 1e-3, 1/2): c + (S(u + h) - S(u - h)) / (2h), u = fract(x), with
// S(y) = min(f, c) - c f (f = fract(y)) the integral of the pulse less its mean, periodic and
// small, so the difference loses little to float32; the floor 1e-3 on h keeps that loss under
// 1e-4 (an edge then ramps over +-1e-3 of x). No exp, one regime; within 0.122 of the exact
// Gaussian pulse train; the error-cost search's cheap form.
T bl_pulsetrain_cheap(T x, P c, T w) {
    T cc = clamp(T(c), 0.0, 1.0);
    T u = fract(x);
    T h = clamp(1.73205080757 * w, 1e-3, 0.5);
    T fh = fract(u + h);
    T fl = fract(u - h);
    T s = (min(fh, cc) - cc * fh) - (min(fl, cc) - cc * fl);
    return cc + s * (0.5 / h);
}

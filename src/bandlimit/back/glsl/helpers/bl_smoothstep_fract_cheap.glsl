// bl_smoothstep_fract_cheap(x, a, b, w): smoothstep(a, b, fract(x)), 0 <= a < b <= 1, averaged
// over a box of half-width h = clamp(sqrt(3) w, 1e-3, 1/2) (bl_pulsetrain_cheap's): the
// difference of its integral G(y) = m floor(y) + R(fract(y)) over 2h, with m = 1 - (a + b) / 2
// the period's mean and R(f) = d s^3 (1 - s/2) + max(f - b, 0), d = b - a,
// s = clamp((f - a) / d, 0, 1), the integral over a period up to f. The floors count the
// periods inside the box, so no m f term enters the difference; the floor 1e-3 on h keeps
// float32's loss under 1e-4 (the drop at the period's end then ramps over +-1e-3 of x). No exp,
// one regime; within 0.122 of the exact Gaussian rise (the pulse train's bound, as b - a -> 0);
// the error-cost search's cheap form.
T bl_smoothstep_fract_cheap(T x, P a, P b, T w) {
    T ta = T(a);
    T tb = T(b);
    T d = max(tb - ta, T(1e-30));
    T k = 1.0 / d;
    T u = fract(x);
    T h = clamp(1.73205080757 * w, 1e-3, 0.5);
    T nh = floor(u + h);
    T nl = floor(u - h);
    T fh = u + h - nh;
    T fl = u - h - nl;
    T sh = clamp((fh - ta) * k, 0.0, 1.0);
    T sl = clamp((fl - ta) * k, 0.0, 1.0);
    T rh = d * sh * sh * sh * (1.0 - 0.5 * sh) + max(fh - tb, T(0.0));
    T rl = d * sl * sl * sl * (1.0 - 0.5 * sl) + max(fl - tb, T(0.0));
    return (rh - rl + (1.0 - 0.5 * (ta + tb)) * (nh - nl)) * (0.5 / h);
}

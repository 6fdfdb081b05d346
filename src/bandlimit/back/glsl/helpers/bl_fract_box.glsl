// bl_fract_box(x, w): the paper's fract2, fract averaged over a box of width sqrt(12) w (the
// same variance as the Gaussian): the difference of its integral (floor(y) + fract(y)^2) / 2.
// For half-width h <= 1/2 only the jump at 0 of the centred u is reachable and the average is
// u + 1 - clamp((u / h + 1) / 2, 0, 1), which avoids the integral's cancellation as h -> 0.
// requires: bl_zscore
T bl_fract_box(T x, T w) {
    T u = x - floor(x + 0.5);
    T h = 1.73205080757 * w;
    T narrow = u + 1.0 - clamp(0.5 * (bl_zscore(u, h) + 1.0), 0.0, 1.0);
    T hs = max(h, T(1e-30));
    T lo = u - hs;
    T hi = u + hs;
    T flo = fract(lo);
    T fhi = fract(hi);
    T wide = ((floor(hi) - floor(lo)) + fhi * fhi - flo * flo) / (4.0 * hs);
    return mix(wide, narrow, BT(step(h, T(0.5))));
}

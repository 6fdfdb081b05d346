// bl_fract(x, w): fract(x) band-limited with the exact Gaussian, the default variant. The
// theta-function series converges fast on one side of w = 0.18 or the other: below, the two
// smoothed jumps next to u = fract(x) (bl_fract_near); above, four terms of the Fourier series
// of Table 1 (bl_fract_far). One branch picks the regime; a vector whose components straddle
// the switch computes both and picks per component.
// requires: bl_fract_far bl_fract_near bl_maxc bl_minc
T bl_fract(T x, T w) {
    T u = fract(x);
    if (bl_maxc(w) <= 0.18) {
        return bl_fract_near(u, w);
    }
    if (bl_minc(w) > 0.18) {  // vector
        return bl_fract_far(u, w);  // vector
    }  // vector
    return mix(bl_fract_far(u, w), bl_fract_near(u, w), BT(step(w, T(0.18))));  // vector
    return bl_fract_far(u, w);  // scalar
}

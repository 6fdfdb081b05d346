// bl_comb(x, w): the smoothed Dirac comb sum_k N(x - k; w^2) = 1 + 2 sum_n e^(-2 pi^2 n^2 w^2)
// cos(2 pi n x), the slope of band-limited floor; split at w = 0.18 as bl_fract.
// requires: bl_comb_far bl_comb_near bl_maxc bl_minc
T bl_comb(T x, T w) {
    T u = fract(x);
    if (bl_maxc(w) <= 0.18) {
        return bl_comb_near(u, w);
    }
    if (bl_minc(w) > 0.18) {  // vector
        return bl_comb_far(u, w);  // vector
    }  // vector
    return mix(bl_comb_far(u, w), bl_comb_near(u, w), BT(step(w, T(0.18))));  // vector
    return bl_comb_far(u, w);  // scalar
}

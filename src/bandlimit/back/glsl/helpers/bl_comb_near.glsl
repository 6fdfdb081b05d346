// bl_comb_near(u, w): the smoothed Dirac comb at u in [0, 1) for w <= 0.18: the two densities
// beside u, (phi(u / w) + phi((1 - u) / w)) / w, on the z of bl_fract_near (one exp each,
// shared with its tails where both are computed).
// requires: bl_normpdf
T bl_comb_near(T u, T w) {
    T iw = 1.0 / max(w, T(1e-30));
    return (bl_normpdf(min(u * iw, 30.0)) + bl_normpdf(min((1.0 - u) * iw, 30.0))) * iw;
}

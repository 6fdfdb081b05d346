// bl_pulsetrain_dx(x, c, w): d/dx of bl_pulsetrain: comb(x) - comb(x - c).
// requires: bl_comb
T bl_pulsetrain_dx(T x, P c, T w) {
    T cc = clamp(T(c), 0.0, 1.0);
    T u = fract(x);
    return bl_comb(u, w) - bl_comb(u - cc, w);
}

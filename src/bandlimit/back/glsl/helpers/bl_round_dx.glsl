// bl_round_dx(x, w): d/dx of bl_round: the comb at fract(x) + 0.5.
// requires: bl_comb
T bl_round_dx(T x, T w) {
    return bl_comb(fract(x) + 0.5, w);
}

// bl_ceil_dx(x, w): d/dx of bl_ceil: the smoothed comb.
// requires: bl_comb
T bl_ceil_dx(T x, T w) {
    return bl_comb(x, w);
}

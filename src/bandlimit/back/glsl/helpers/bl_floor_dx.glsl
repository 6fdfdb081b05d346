// bl_floor_dx(x, w): d/dx of bl_floor: the smoothed comb.
// requires: bl_comb
T bl_floor_dx(T x, T w) {
    return bl_comb(x, w);
}

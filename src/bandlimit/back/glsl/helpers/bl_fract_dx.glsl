// bl_fract_dx(x, w): d/dx of bl_fract: 1 - comb (slope 1 between the smoothed jumps).
// requires: bl_comb
T bl_fract_dx(T x, T w) {
    return 1.0 - bl_comb(x, w);
}

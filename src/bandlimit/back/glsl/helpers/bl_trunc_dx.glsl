// bl_trunc_dx(x, w): d/dx of bl_trunc: comb - N(x; w^2).
// requires: bl_comb bl_density
T bl_trunc_dx(T x, T w) {
    return bl_comb(x, w) - bl_density(x, w);
}

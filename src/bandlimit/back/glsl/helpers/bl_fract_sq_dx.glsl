// bl_fract_sq_dx(x, w): d/dx of bl_fract_sq: 2 fract^(x, w) - comb(x, w) (each jump drops by 1).
// requires: bl_comb bl_fract
T bl_fract_sq_dx(T x, T w) {
    return 2.0 * bl_fract(x, w) - bl_comb(x, w);
}

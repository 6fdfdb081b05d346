// bl_fract_pow4_dx(x, w): d/dx of bl_fract_pow4: 4 fract^3^(x, w) - comb(x, w) (each jump drops by 1).
// requires: bl_comb bl_fract_cube
T bl_fract_pow4_dx(T x, T w) {
    return 4.0 * bl_fract_cube(x, w) - bl_comb(x, w);
}

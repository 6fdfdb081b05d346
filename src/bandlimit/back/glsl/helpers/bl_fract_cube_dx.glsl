// bl_fract_cube_dx(x, w): d/dx of bl_fract_cube: 3 fract^2^(x, w) - comb(x, w) (each jump drops by 1).
// requires: bl_comb bl_fract_sq
T bl_fract_cube_dx(T x, T w) {
    return 3.0 * bl_fract_sq(x, w) - bl_comb(x, w);
}

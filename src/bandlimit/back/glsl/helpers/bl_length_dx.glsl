// bl_length_dx(x, w): d/dx of bl_length: 2 Phi(x / w) - 1.
// requires: bl_abs_dx
T bl_length_dx(T x, T w) {
    return bl_abs_dx(x, w);
}

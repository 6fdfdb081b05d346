// bl_exp_dx(x, w): d/dx of bl_exp (itself).
// requires: bl_exp
T bl_exp_dx(T x, T w) {
    return bl_exp(x, w);
}

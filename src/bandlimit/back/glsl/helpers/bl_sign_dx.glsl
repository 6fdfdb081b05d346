// bl_sign_dx(x, w): d/dx of bl_sign: 2 N(x; w^2).
// requires: bl_density
T bl_sign_dx(T x, T w) {
    return 2.0 * bl_density(x, w);
}

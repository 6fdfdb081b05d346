// bl_step_dx(edge, x, w): d/dx of bl_step: N(x - edge; w^2).
// requires: bl_density
T bl_step_dx(P edge, T x, T w) {
    return bl_density(x - T(edge), w);
}

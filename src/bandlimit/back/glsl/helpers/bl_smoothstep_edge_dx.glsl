// bl_smoothstep_edge_dx(e0, e1, x, w): d/dx of bl_smoothstep_edge (with the edges held: the
// compiler's chain rule takes it with respect to x - e0).
// requires: bl_smoothstep_dx
T bl_smoothstep_edge_dx(P e0, P e1, T x, T w) {
    return bl_smoothstep_dx(e0, e1, x, w);
}

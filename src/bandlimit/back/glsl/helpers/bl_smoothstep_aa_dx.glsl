// bl_smoothstep_aa_dx(e0, e1, x, w): d/dx of bl_smoothstep_aa.
// requires: bl_smoothstep_dx
T bl_smoothstep_aa_dx(P e0, P e1, T x, T w) {
    return bl_smoothstep_dx(e0, e1, x, w);
}

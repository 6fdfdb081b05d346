// bl_smoothstep_edge(e0, e1, x, w): smoothstep(e0, e1, x) band-limited for edges that move
// with the pixel at a constant gap e1 - e0: the value is a function of x - e0 alone, so the
// uniform-edge form is exact with w the footprint of x - e0 (the compiler passes that w).
// requires: bl_smoothstep
T bl_smoothstep_edge(P e0, P e1, T x, T w) {
    return bl_smoothstep(e0, e1, x, w);
}

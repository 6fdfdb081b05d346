// bl_smoothstep_aa(e0, e1, x, w): the hand-written antialiasing smoothstep, edges built from
// screen derivatives (+-k fwidth(d)), band-limited: the edges are the pixel's own (the same at
// one sample and under supersampling), so the uniform-edge form with w the footprint of x.
// requires: bl_smoothstep
T bl_smoothstep_aa(P e0, P e1, T x, T w) {
    return bl_smoothstep(e0, e1, x, w);
}

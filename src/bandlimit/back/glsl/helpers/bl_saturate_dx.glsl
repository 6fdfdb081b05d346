// bl_saturate_dx(x, w): d/dx of bl_saturate.
// requires: bl_clamp_dx
T bl_saturate_dx(T x, T w) {
    return bl_clamp_dx(x, 0.0, 1.0, w);
}

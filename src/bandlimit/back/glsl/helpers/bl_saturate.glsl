// bl_saturate(x, w): saturate(x) = clamp(x, 0, 1) band-limited (Table 1).
// requires: bl_clamp
T bl_saturate(T x, T w) {
    return bl_clamp(x, 0.0, 1.0, w);
}

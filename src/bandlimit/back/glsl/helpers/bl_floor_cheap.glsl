// bl_floor_cheap(x, w): floor averaged over bl_fract_cheap's box: x - bl_fract_cheap(x, w).
// requires: bl_fract_cheap
T bl_floor_cheap(T x, T w) {
    return x - bl_fract_cheap(x, w);
}

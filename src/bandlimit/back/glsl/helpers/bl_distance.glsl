// bl_distance(a, b, w): distance(a, b) = |a - b| of floats band-limited: bl_length(a - b, w),
// w the footprint of a - b (either argument may vary).
// requires: bl_length
T bl_distance(T a, T b, T w) {
    return bl_length(a - b, w);
}

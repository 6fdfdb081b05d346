// bl_distance(a, b, w): distance(a, b) = |a - b| of floats band-limited: the folded normal of
// a - b, w the footprint of a - b (either argument may vary).
// requires: bl_abs
T bl_distance(T a, P b, T w) {
    return bl_abs(a - T(b), w);
}

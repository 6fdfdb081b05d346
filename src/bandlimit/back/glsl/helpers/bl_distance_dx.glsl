// bl_distance_dx(a, b, w): d/da of bl_distance.
// requires: bl_length_dx
T bl_distance_dx(T a, T b, T w) {
    return bl_length_dx(a - b, w);
}

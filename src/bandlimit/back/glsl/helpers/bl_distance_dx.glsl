// bl_distance_dx(a, b, w): d/da of bl_distance.
// requires: bl_abs_dx
T bl_distance_dx(T a, P b, T w) {
    return bl_abs_dx(a - T(b), w);
}

// bl_length(x, w): length(x) = |x| of a float band-limited: the folded normal, exactly bl_abs.
// (A vector call of length reduces its components: the compiler builds it from the squared
// distance's moments and bl_sqrt_mean, rewrite/distance_sites.py.)
// requires: bl_abs
T bl_length(T x, T w) {
    return bl_abs(x, w);
}

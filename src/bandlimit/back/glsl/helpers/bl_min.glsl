// bl_min(x, c, w): min(x, c) band-limited for uniform c: x - relu(x - c), written
// min(x, c) - kink(x - c).
// requires: bl_kink
T bl_min(T x, P c, T w) {
    return min(x, T(c)) - bl_kink(x - T(c), w);
}

// bl_max(x, c, w): max(x, c) band-limited for uniform c: c + relu(x - c), written
// max(x, c) + kink(x - c).
// requires: bl_kink
T bl_max(T x, P c, T w) {
    return max(x, T(c)) + bl_kink(x - T(c), w);
}

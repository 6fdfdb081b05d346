// bl_sqrt(x, w): sqrt(max(x, 0)) band-limited: bl_powp with p = 1/2.
// requires: bl_powp
T bl_sqrt(T x, T w) {
    return bl_powp(x, T(0.5), w);
}

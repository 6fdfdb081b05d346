// bl_dot_self_dx(x, w): d/dx of bl_dot_self: 2x.
T bl_dot_self_dx(T x, T w) {
    return 2.0 * x;
}

// bl_square_dx(x, w): d/dx of bl_square.
T bl_square_dx(T x, T w) {
    return 2.0 * x;
}

// bl_cube_dx(x, w): d/dx of bl_cube.
T bl_cube_dx(T x, T w) {
    return 3.0 * (x * x + w * w);
}

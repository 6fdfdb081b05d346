// bl_pow4_dx(x, w): d/dx of bl_pow4.
T bl_pow4_dx(T x, T w) {
    return 4.0 * x * (x * x + 3.0 * w * w);
}

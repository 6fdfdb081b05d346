// bl_cube(x, w): x^3 band-limited: x^3 + 3 x w^2 (odd Gaussian moments vanish).
T bl_cube(T x, T w) {
    return x * (x * x + 3.0 * w * w);
}

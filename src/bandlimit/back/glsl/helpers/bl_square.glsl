// bl_square(x, w): x^2 band-limited (Table 1): x^2 + w^2.
T bl_square(T x, T w) {
    return x * x + w * w;
}

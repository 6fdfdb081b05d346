// bl_pow4(x, w): x^4 band-limited: x^4 + 6 x^2 w^2 + 3 w^4 (E[Z^4] = 3).
T bl_pow4(T x, T w) {
    T x2 = x * x;
    T w2 = w * w;
    return x2 * x2 + 6.0 * x2 * w2 + 3.0 * w2 * w2;
}

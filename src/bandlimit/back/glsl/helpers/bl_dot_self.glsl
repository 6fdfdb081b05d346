// bl_dot_self(x, w): dot(x, x) = x^2 of a float band-limited: E[X^2] = x^2 + w^2, exact for any
// distribution of mean x and standard deviation w (vector calls sum it over the components).
T bl_dot_self(T x, T w) {
    return x * x + w * w;
}

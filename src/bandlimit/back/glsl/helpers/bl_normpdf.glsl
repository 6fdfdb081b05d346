// bl_normpdf(z): the standard normal density exp(-z^2 / 2) / sqrt(2 pi).
T bl_normpdf(T z) {
    return 0.39894228040 * exp(-0.5 * z * z);
}

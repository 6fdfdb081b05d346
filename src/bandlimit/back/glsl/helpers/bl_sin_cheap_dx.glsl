// bl_sin_cheap_dx(x, w): d/dx of bl_sin_cheap: cos(x) e^(-w^2/2), unreduced.
T bl_sin_cheap_dx(T x, T w) {
    return cos(x) * exp(-0.5 * w * w);
}

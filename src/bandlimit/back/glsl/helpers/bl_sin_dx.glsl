// bl_sin_dx(x, w): d/dx of bl_sin: cos(x) e^(-w^2/2).
// requires: bl_reduce2pi
T bl_sin_dx(T x, T w) {
    return cos(bl_reduce2pi(x)) * exp(-0.5 * w * w);
}

// bl_cos_dx(x, w): d/dx of bl_cos: -sin(x) e^(-w^2/2).
// requires: bl_reduce2pi
T bl_cos_dx(T x, T w) {
    return -sin(bl_reduce2pi(x)) * exp(-0.5 * w * w);
}

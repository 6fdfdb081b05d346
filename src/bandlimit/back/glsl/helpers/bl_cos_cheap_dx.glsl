// bl_cos_cheap_dx(x, w): d/dx of bl_cos_cheap: -sin(x) e^(-w^2/2), unreduced.
T bl_cos_cheap_dx(T x, T w) {
    return -sin(x) * exp(-0.5 * w * w);
}

// bl_cos(x, w): cos(x) band-limited (Table 1): cos(x) e^(-w^2/2); affine arguments as bl_sin.
// requires: bl_reduce2pi
T bl_cos(T x, T w) {
    return cos(bl_reduce2pi(x)) * exp(-0.5 * w * w);
}

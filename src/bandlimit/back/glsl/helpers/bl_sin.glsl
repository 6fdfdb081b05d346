// bl_sin(x, w): sin(x) band-limited (Table 1): sin(x) e^(-w^2/2). For sin(k u + b) pass
// x = k u + b with its own footprint w = |k| w_u.
// requires: bl_reduce2pi
T bl_sin(T x, T w) {
    return sin(bl_reduce2pi(x)) * exp(-0.5 * w * w);
}

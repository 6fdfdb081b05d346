// bl_sqrt_dx(x, w): d/dx of bl_sqrt.
// requires: bl_powp_dx
T bl_sqrt_dx(T x, T w) {
    return bl_powp_dx(x, T(0.5), w);
}

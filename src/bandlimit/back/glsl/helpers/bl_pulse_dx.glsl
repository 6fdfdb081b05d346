// bl_pulse_dx(a, b, x, w): d/dx of bl_pulse.
// requires: bl_density
T bl_pulse_dx(P a, P b, T x, T w) {
    return bl_density(x - T(a), w) - bl_density(x - T(b), w);
}

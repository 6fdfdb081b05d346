// bl_max2(a, b, w): max(a, b) band-limited where both arguments vary (an SDF intersection):
// E[max(A, B)] = E[B] + E[relu(A - B)], exact whenever A - B is Gaussian with standard
// deviation w (Clark 1961: a Phi(alpha) + b Phi(-alpha) + w phi(alpha), alpha = (a - b) / w,
// w^2 = s_a^2 + s_b^2 - 2 rho s_a s_b), written max(a, b) + kink(a - b) so that it stays exact
// in float32 for |a - b| >> w and returns max(a, b) at w = 0.
// requires: bl_kink
T bl_max2(T a, P b, T w) {
    return max(a, T(b)) + bl_kink(a - T(b), w);
}

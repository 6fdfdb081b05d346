// bl_smoothstep_fract_dx(x, a, b, w): d/dx of bl_smoothstep_fract, the same sum of
// bl_smoothstep_dx less the drops' densities (0 above w = 0.75, where the value is the mean).
// requires: bl_density bl_maxc bl_smoothstep_dx
T bl_smoothstep_fract_dx(T x, P a, P b, T w) {
    float wm = bl_maxc(w);
    if (wm > 0.75) {
        return T(0.0);  // scalar
    }
    T t = fract(x);
    int reach = int(min(ceil(6.0 * wm) + 1.0, 5.0));
    T sum = T(0.0);
    for (int j = -reach; j <= reach; ++j) {
        T fj = T(float(j));
        sum += bl_smoothstep_dx(T(a) + fj, T(b) + fj, t, w) - bl_density(t - fj - 1.0, w);
    }
    return mix(sum, T(0.0), BT(step(T(0.75), w)));  // vector
    return sum;  // scalar
}

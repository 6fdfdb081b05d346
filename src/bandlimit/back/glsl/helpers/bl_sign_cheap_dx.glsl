// bl_sign_cheap_dx(x, w): d/dx of bl_sign_cheap: 2 * 3/(4a) (1 - s^2), s = x / a in [-1, 1].
T bl_sign_cheap_dx(T x, T w) {
    T a = max(2.2360679775 * w, T(1e-30));
    T s = clamp(x / a, -1.0, 1.0);
    return 1.5 * (1.0 - s * s) / a;
}

// bl_sign_dx(x, w): d/dx of bl_sign: 2 N(x; w^2) = 2 phi(|z|) / w, on bl_sign's z.
// requires: bl_normpdf
T bl_sign_dx(T x, T w) {
    T z = clamp(x / max(w, T(1e-30)), -30.0, 30.0);
    return 2.0 * bl_normpdf(abs(z)) / max(w, T(1e-30));
}

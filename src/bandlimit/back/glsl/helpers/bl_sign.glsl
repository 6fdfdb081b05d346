// bl_sign(x, w): sign(x) band-limited: erf(x / (w sqrt 2)) = 2 Phi(z) - 1 = sign(z) (1 - 2 Q(|z|)),
// z = x / w, from one bl_normtail (absolute accuracy 2e-7; bl_sign_dx's density of the same
// |z| shares its exp).
// requires: bl_normtail
T bl_sign(T x, T w) {
    T z = clamp(x / max(w, T(1e-30)), -30.0, 30.0);
    return sign(z) * (1.0 - 2.0 * bl_normtail(abs(z)));
}

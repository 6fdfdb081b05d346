// bl_length(x, w): length(x) = |x| of a float band-limited by the gamma match of x^2
// (rewrite/distance_forms.py): E[D] = x^2 + w^2, Var D = 4x^2w^2 + 2w^4, so s = Var D / E[D]^2 =
// 2t(2 - t) with t = w^2 / E[D], and E|X| = sqrt(E[D]) r(s), r^2 = (1 + a s) / (1 + (a + 1/4) s +
// (a / pi) s^2). Within 0.032 w of the folded normal; componentwise (vector calls of length are
// built from the squared distance's moments and bl_sqrt_mean instead).
T bl_length(T x, T w) {
    T ed = x * x + w * w;
    T t = w * w / max(ed, T(1e-37));
    T s = 2.0 * t * (2.0 - t);
    T r2 = (1.0 + 0.554673 * s) / (1.0 + 0.804673 * s + 0.176558 * s * s);
    return sqrt(ed * r2);
}

// bl_length_dx(x, w): d/dx of bl_length: (x / sqrt(E[D])) (r - 4t(1 - t) (dr^2/ds) / r).
T bl_length_dx(T x, T w) {
    T ed = x * x + w * w;
    T t = w * w / max(ed, T(1e-37));
    T s = 2.0 * t * (2.0 - t);
    T num = 1.0 + 0.554673 * s;
    T den = 1.0 + 0.804673 * s + 0.176558 * s * s;
    T r = sqrt(num / den);
    T dr2 = (0.554673 * den - num * (0.804673 + 0.353116 * s)) / (den * den);
    return x * inversesqrt(max(ed, T(1e-37))) * (r - 4.0 * t * (1.0 - t) * dr2 / r);
}

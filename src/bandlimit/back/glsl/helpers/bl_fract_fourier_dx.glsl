// bl_fract_fourier_dx(x, w): d/dx of bl_fract_fourier: -2 sum_{n <= N} q^(n^2) cos(2 pi n x).
// requires: bl_maxc
T bl_fract_fourier_dx(T x, T w) {
    T u = x - floor(x + 0.5);  // centred: a smaller angle, a smaller rounding of it
    T need = ceil(0.45 / max(w, T(1e-30)));
    T terms = mix(max(need, T(1.0)), T(0.0), BT(step(512.5, need)));
    T s1 = sin(6.28318530718 * u);
    T c1 = cos(6.28318530718 * u);
    T a = -19.7392088022 * w * w;
    T s = s1;
    T c = c1;
    T total = T(0.0);
    float last = bl_maxc(terms);
    for (int n = 1; n <= 512; ++n) {
        float fn = float(n);
        if (fn > last) break;
        total += step(fn, terms) * exp(a * fn * fn) * c;
        T s_next = s * c1 + c * s1;
        c = c * c1 - s * s1;
        s = s_next;
    }
    return mix(-2.0 * total, T(1.0), BT(step(terms, T(0.0))));
}

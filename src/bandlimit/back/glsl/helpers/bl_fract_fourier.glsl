// bl_fract_fourier(x, w): the paper's fract1, Table 1's Fourier series truncated at
// N = ceil(0.45 / w) terms, which bounds the dropped tail by E1(4) / (2 pi) ~ 6e-4. Where N
// would exceed 512 (w < 8.8e-4) it returns fract(x). Harmonics by rotation, each damping
// factor by its own exp (products of q would drift by n^2 ulps); components whose own N is
// reached stop adding terms.
// requires: bl_maxc
T bl_fract_fourier(T x, T w) {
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
        total += step(fn, terms) * exp(a * fn * fn) * s / fn;
        T s_next = s * c1 + c * s1;
        c = c * c1 - s * s1;
        s = s_next;
    }
    return mix(0.5 - 0.31830988618 * total, fract(x), BT(step(terms, T(0.0))));
}

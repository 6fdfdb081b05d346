// bl_pown_dx(x, n, w): d/dx of bl_pown: n E[X^(n-1)] (the recurrence one step short).
// requires: bl_pown_step
T bl_pown_dx(T x, P n, T w) {
    T k = floor(T(n) + 0.5);
    T v = min(w, T(1e18));
    T w2 = v * v;
    T a = T(1.0);
    T b = x;
    T r = mix(x, T(1.0), BT(1.0 - step(0.5, abs(k - 1.0))));  // n = 1: M_0
    for (int j = 2; j <= 7; j++) {
        T c = bl_pown_step(x, a, b, w2, float(j));
        a = b;
        b = c;
        r = mix(r, b, BT(1.0 - step(0.5, abs(k - 1.0 - float(j)))));
    }
    return clamp(k * r, -3e38, 3e38);
}

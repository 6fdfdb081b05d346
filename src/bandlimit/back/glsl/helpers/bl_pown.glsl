// bl_pown(x, n, w): pow(x, n) band-limited for a constant integer n (5..8): E[X^n] for
// X ~ N(x, w^2) by the Gaussian moment recurrence M_j = x M_(j-1) + (j - 1) w^2 M_(j-2)
// (exact; the original is x^n, as x^3 and x^4 are for cube and pow4). Each component stops at
// its own n; both terms and the sum are clamped to +-3e38, so a moment beyond float32
// (105 w^8 at w = 1e6) saturates instead of making inf - inf.
// requires: bl_pown_step
T bl_pown(T x, P n, T w) {
    T k = floor(T(n) + 0.5);
    T v = min(w, T(1e18));
    T w2 = v * v;
    T a = T(1.0);
    T b = x;
    T r = x;
    for (int j = 2; j <= 8; j++) {
        T c = bl_pown_step(x, a, b, w2, float(j));
        a = b;
        b = c;
        r = mix(r, b, BT(1.0 - step(0.5, abs(k - float(j)))));
    }
    return r;
}

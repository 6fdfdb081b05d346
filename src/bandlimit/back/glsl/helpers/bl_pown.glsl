// bl_pown(x, n, w): pow(x, n) band-limited for a constant integer n (5..8): E[X^n] for
// X ~ N(x, w^2) by the Gaussian moment recurrence M_j = x M_(j-1) + (j - 1) w^2 M_(j-2)
// (exact; the original is x^n, as x^3 and x^4 are for cube and pow4).
// requires: bl_maxc
T bl_pown(T x, P n, T w) {
    int k = int(bl_maxc(T(n)) + 0.5);
    T w2 = w * w;
    T a = T(1.0);
    T b = x;
    for (int j = 2; j <= 8; j++) {
        if (j > k) break;
        T c = x * b + float(j - 1) * w2 * a;
        a = b;
        b = c;
    }
    return b;
}

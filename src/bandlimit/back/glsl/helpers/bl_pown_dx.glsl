// bl_pown_dx(x, n, w): d/dx of bl_pown: n E[X^(n-1)] (the recurrence one step short).
// requires: bl_maxc
T bl_pown_dx(T x, P n, T w) {
    int k = int(bl_maxc(T(n)) + 0.5);
    T w2 = w * w;
    T a = T(1.0);
    T b = x;
    for (int j = 2; j <= 8; j++) {
        if (j > k - 1) break;
        T c = x * b + float(j - 1) * w2 * a;
        a = b;
        b = c;
    }
    return float(k) * b;
}

// bl_pown_step(x, a, b, w2, j): one step of the Gaussian moment recurrence of bl_pown,
// M_j = x M_(j-1) + (j - 1) w^2 M_(j-2) with a = M_(j-2), b = M_(j-1); each term and the sum
// clamped to +-3e38 (finite operands never make NaN: the sum saturates).
T bl_pown_step(T x, T a, T b, T w2, float j) {
    T s = clamp(x * b, -3e38, 3e38) + clamp((j - 1.0) * w2 * a, -3e38, 3e38);
    return clamp(s, -3e38, 3e38);
}

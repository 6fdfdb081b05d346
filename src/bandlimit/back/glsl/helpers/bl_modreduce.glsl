// bl_modreduce(x, c): x - k c for k = floor(x / c), computed without float32's rounding of k c:
// c splits into c_hi (its top 8 significant bits, so k c_hi is exact for |k| < 65536) and the
// exact rest c_lo. The result is within one period of [0, c) (k may be off by one) and keeps
// ~1e-6 accuracy at |x| = 1e4, where x - c floor(x / c) loses 1e-3.
T bl_modreduce(T x, T c) {
    T k = floor(x / c);
    T c_hi = uintBitsToFloat(floatBitsToUint(c) & 0xFFFF0000u);
    T c_lo = c - c_hi;
    return (x - k * c_hi) - k * c_lo;
}

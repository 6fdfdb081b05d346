// bl_zscore(x, w): x / w, safe for w = 0: clamped to +-30, where the normal CDF is 0 or 1 and
// the density 0 in float32, so no helper divides by zero or multiplies infinity by zero.
T bl_zscore(T x, T w) {
    return clamp(x / max(w, T(1e-30)), -30.0, 30.0);
}

// bl_cos_cheap(x, w): cos(x) e^(-w^2/2), as bl_cos but without bl_reduce2pi: x reaches the
// GPU's own cos as it does in the original shader (exact in real arithmetic; at large |x| as
// accurate as the original on that GPU). The error-cost search's cheap form (7 ops less).
T bl_cos_cheap(T x, T w) {
    return cos(x) * exp(-0.5 * w * w);
}

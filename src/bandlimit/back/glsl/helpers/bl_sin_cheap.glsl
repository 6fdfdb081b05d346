// bl_sin_cheap(x, w): sin(x) e^(-w^2/2), as bl_sin but without bl_reduce2pi: x reaches the
// GPU's own sin as it does in the original shader (exact in real arithmetic; at large |x| as
// accurate as the original on that GPU). The error-cost search's cheap form (7 ops less).
T bl_sin_cheap(T x, T w) {
    return sin(x) * exp(-0.5 * w * w);
}

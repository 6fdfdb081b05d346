// bl_min2(a, b, w): min(a, b) band-limited where both arguments vary (an SDF union):
// min(a, b) = a - relu(a - b), so E[min(A, B)] = E[A] - E[relu(A - B)], exact whenever
// A - B is Gaussian with standard deviation w; written min(a, b) - kink(a - b).
// requires: bl_kink
T bl_min2(T a, P b, T w) {
    return min(a, T(b)) - bl_kink(a - T(b), w);
}

// bl_abs(x, w): abs(x) band-limited (Table 1): x erf(x / (w sqrt 2)) + w sqrt(2/pi) e^(-x^2/2w^2),
// written |x| + 2 kink(x) so that it stays exact in float32 for |x| >> w.
// requires: bl_kink
T bl_abs(T x, T w) {
    return abs(x) + 2.0 * bl_kink(x, w);
}

// bl_clamp(x, lo, hi, w): clamp(x, lo, hi) band-limited for uniform lo <= hi:
// lo + relu(x - lo) - relu(x - hi), written clamp(x, lo, hi) + kink(x - lo) - kink(x - hi).
// Where w >= 10 (hi - lo) the two kinks cancel in float32; there the midpoint expansion of
// lo + integral_lo^hi Phi((x - t) / w) dt is used (error < 3e-8 (hi - lo)).
// requires: bl_kink bl_maxc bl_minc bl_normcdf bl_normpdf bl_zscore
T bl_clamp(T x, P lo, P hi, T w) {
    T a = T(lo);
    T b = T(hi);
    T span = b - a;
    T excess = w - 10.0 * span;  // >= 0: the wide form
    T plain = T(0.0);
    T wide = T(0.0);
    if (bl_minc(excess) < 0.0) {
        plain = clamp(x, a, b) + bl_kink(x - a, w) - bl_kink(x - b, w);
        return plain;  // scalar
    }
    if (bl_maxc(excess) >= 0.0) {
        T z = bl_zscore(x - 0.5 * (a + b), w);
        T r = min(span / max(w, T(1e-30)), T(1.0));
        T r2 = r * r;
        T phi = bl_normpdf(z);
        wide = a + span * (bl_normcdf(z) - r2 * z * phi / 24.0
            - r2 * r2 * (z * z * z - 3.0 * z) * phi / 1920.0);
    }
    return mix(plain, wide, BT(step(0.0, excess)));  // vector
    return wide;  // scalar
}

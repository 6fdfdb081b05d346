// bl_density(x, w): the normal density N(x; w^2) = phi(x / w) / w, the slope of a smoothed unit
// step; large but finite as w -> 0. One 1/w for the z-score and the scale (clamped as
// bl_zscore).
// requires: bl_normpdf
T bl_density(T x, T w) {
    T iw = 1.0 / max(w, T(1e-30));
    return bl_normpdf(clamp(x * iw, -30.0, 30.0)) * iw;
}

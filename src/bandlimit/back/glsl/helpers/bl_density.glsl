// bl_density(x, w): the normal density N(x; w^2) = phi(x / w) / w, the slope of a smoothed unit
// step; large but finite as w -> 0.
// requires: bl_normpdf bl_zscore
T bl_density(T x, T w) {
    return bl_normpdf(bl_zscore(x, w)) / max(w, T(1e-30));
}

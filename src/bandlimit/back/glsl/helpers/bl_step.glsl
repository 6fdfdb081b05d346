// bl_step(edge, x, w): step(edge, x) band-limited (Table 1): Phi((x - edge) / w). Exact when
// edge varies too, with w the footprint of x - edge.
// requires: bl_cdf bl_zscore
T bl_step(P edge, T x, T w) {
    return bl_cdf(bl_zscore(x - T(edge), w));
}

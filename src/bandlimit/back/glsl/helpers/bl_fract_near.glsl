// bl_fract_near(u, w): the exact Gaussian fract of u in [0, 1) for w <= 0.18 (the small-w
// regime of bl_fract): the two smoothed jumps beside u, u + Q(u / w) - Q((1 - u) / w) with
// Q = 1 - Phi; both z are >= 0, so no sign handling, and one 1/w for both (the next jumps are
// > 5.5 w away).
// requires: bl_normtail
T bl_fract_near(T u, T w) {
    T iw = 1.0 / max(w, T(1e-30));
    return u + bl_normtail(min(u * iw, 30.0)) - bl_normtail(min((1.0 - u) * iw, 30.0));
}

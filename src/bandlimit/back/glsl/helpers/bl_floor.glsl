// bl_floor(x, w): floor(x) band-limited (Table 1): x - fract^(x, w).
// requires: bl_fract
T bl_floor(T x, T w) {
    return x - bl_fract(x, w);
}

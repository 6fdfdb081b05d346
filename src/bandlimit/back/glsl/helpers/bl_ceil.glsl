// bl_ceil(x, w): ceil(x) band-limited (Table 1): floor^(x, w) + 1 (ceil = floor + 1 off the
// integers).
// requires: bl_fract
T bl_ceil(T x, T w) {
    return (x + 1.0) - bl_fract(x, w);
}

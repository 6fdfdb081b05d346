// bl_fract_pow4(x, w): the composite fract(x)^4 band-limited, E[fract(X)^4] for X ~ N(x, w^2): the
// .w component of bl_fract_moments (truncated normal moments at the three jumps nearest x for
// w <= 0.27, three Fourier harmonics above; docs/builtins.md), componentwise for vectors.
// generic: no
// requires: bl_fract_moments
float bl_fract_pow4(float x, float w) {
    return bl_fract_moments(x, w).w;
}
vec2 bl_fract_pow4(vec2 x, vec2 w) {
    return vec2(bl_fract_moments(x.x, w.x).w, bl_fract_moments(x.y, w.y).w);
}
vec3 bl_fract_pow4(vec3 x, vec3 w) {
    return vec3(bl_fract_moments(x.x, w.x).w, bl_fract_moments(x.y, w.y).w, bl_fract_moments(x.z, w.z).w);
}
vec4 bl_fract_pow4(vec4 x, vec4 w) {
    return vec4(bl_fract_moments(x.x, w.x).w, bl_fract_moments(x.y, w.y).w, bl_fract_moments(x.z, w.z).w,
                bl_fract_moments(x.w, w.w).w);
}

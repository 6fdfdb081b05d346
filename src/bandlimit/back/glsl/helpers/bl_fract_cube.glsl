// bl_fract_cube(x, w): the composite fract(x)^3 band-limited, E[fract(X)^3] for X ~ N(x, w^2): the
// .z component of bl_fract_moments (truncated normal moments at the three jumps nearest x for
// w <= 0.27, three Fourier harmonics above; docs/builtins.md), componentwise for vectors.
// generic: no
// requires: bl_fract_moments
float bl_fract_cube(float x, float w) {
    return bl_fract_moments(x, w).z;
}
vec2 bl_fract_cube(vec2 x, vec2 w) {
    return vec2(bl_fract_moments(x.x, w.x).z, bl_fract_moments(x.y, w.y).z);
}
vec3 bl_fract_cube(vec3 x, vec3 w) {
    return vec3(bl_fract_moments(x.x, w.x).z, bl_fract_moments(x.y, w.y).z, bl_fract_moments(x.z, w.z).z);
}
vec4 bl_fract_cube(vec4 x, vec4 w) {
    return vec4(bl_fract_moments(x.x, w.x).z, bl_fract_moments(x.y, w.y).z, bl_fract_moments(x.z, w.z).z,
                bl_fract_moments(x.w, w.w).z);
}

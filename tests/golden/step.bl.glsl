// Band-limited by bandlimit 0.1.0 from step.glsl
// footprint=jacobian fract=default sigma=1 sites=1/1

// bl_erfc(x): the complementary error function, float32-accurate on all reals.
// Numerical Recipes' Chebyshev fit (Press et al., "erfcc", section 6.2): relative error < 1.2e-7
// for x >= 0, so tails keep their relative accuracy; erfc(-x) = 2 - erfc(x).
float bl_erfc(float x) {
    float z = abs(x);
    float t = 1.0 / (1.0 + 0.5 * z);
    float p = -1.26551223 + t * (1.00002368 + t * (0.37409196 + t * (0.09678418
        + t * (-0.18628806 + t * (0.27886807 + t * (-1.13520398 + t * (1.48851587
        + t * (-0.82215223 + t * 0.17087277))))))));
    float r = t * exp(p - z * z);
    return mix(r, 2.0 - r, bool(step(0.0, -x)));
}

vec2 bl_erfc(vec2 x) {
    vec2 z = abs(x);
    vec2 t = 1.0 / (1.0 + 0.5 * z);
    vec2 p = -1.26551223 + t * (1.00002368 + t * (0.37409196 + t * (0.09678418
        + t * (-0.18628806 + t * (0.27886807 + t * (-1.13520398 + t * (1.48851587
        + t * (-0.82215223 + t * 0.17087277))))))));
    vec2 r = t * exp(p - z * z);
    return mix(r, 2.0 - r, bvec2(step(0.0, -x)));
}

vec3 bl_erfc(vec3 x) {
    vec3 z = abs(x);
    vec3 t = 1.0 / (1.0 + 0.5 * z);
    vec3 p = -1.26551223 + t * (1.00002368 + t * (0.37409196 + t * (0.09678418
        + t * (-0.18628806 + t * (0.27886807 + t * (-1.13520398 + t * (1.48851587
        + t * (-0.82215223 + t * 0.17087277))))))));
    vec3 r = t * exp(p - z * z);
    return mix(r, 2.0 - r, bvec3(step(0.0, -x)));
}

vec4 bl_erfc(vec4 x) {
    vec4 z = abs(x);
    vec4 t = 1.0 / (1.0 + 0.5 * z);
    vec4 p = -1.26551223 + t * (1.00002368 + t * (0.37409196 + t * (0.09678418
        + t * (-0.18628806 + t * (0.27886807 + t * (-1.13520398 + t * (1.48851587
        + t * (-0.82215223 + t * 0.17087277))))))));
    vec4 r = t * exp(p - z * z);
    return mix(r, 2.0 - r, bvec4(step(0.0, -x)));
}

// bl_normcdf(z): the standard normal CDF, 0.5 * erfc(-z / sqrt(2)): relative accuracy in the
// lower tail, absolute accuracy 1e-7 everywhere.
float bl_normcdf(float z) {
    return 0.5 * bl_erfc(-0.70710678119 * z);
}

vec2 bl_normcdf(vec2 z) {
    return 0.5 * bl_erfc(-0.70710678119 * z);
}

vec3 bl_normcdf(vec3 z) {
    return 0.5 * bl_erfc(-0.70710678119 * z);
}

vec4 bl_normcdf(vec4 z) {
    return 0.5 * bl_erfc(-0.70710678119 * z);
}

// bl_zscore(x, w): x / w, safe for w = 0: clamped to +-30, where the normal CDF is 0 or 1 and
// the density 0 in float32, so no helper divides by zero or multiplies infinity by zero.
float bl_zscore(float x, float w) {
    return clamp(x / max(w, float(1e-30)), -30.0, 30.0);
}

vec2 bl_zscore(vec2 x, vec2 w) {
    return clamp(x / max(w, vec2(1e-30)), -30.0, 30.0);
}

vec3 bl_zscore(vec3 x, vec3 w) {
    return clamp(x / max(w, vec3(1e-30)), -30.0, 30.0);
}

vec4 bl_zscore(vec4 x, vec4 w) {
    return clamp(x / max(w, vec4(1e-30)), -30.0, 30.0);
}

// bl_step(edge, x, w): step(edge, x) band-limited (Table 1): Phi((x - edge) / w). Exact when
// edge varies too, with w the footprint of x - edge.
float bl_step(float edge, float x, float w) {
    return bl_normcdf(bl_zscore(x - float(edge), w));
}

vec2 bl_step(vec2 edge, vec2 x, vec2 w) {
    return bl_normcdf(bl_zscore(x - vec2(edge), w));
}

vec2 bl_step(float edge, vec2 x, vec2 w) {
    return bl_normcdf(bl_zscore(x - vec2(edge), w));
}

vec3 bl_step(vec3 edge, vec3 x, vec3 w) {
    return bl_normcdf(bl_zscore(x - vec3(edge), w));
}

vec3 bl_step(float edge, vec3 x, vec3 w) {
    return bl_normcdf(bl_zscore(x - vec3(edge), w));
}

vec4 bl_step(vec4 edge, vec4 x, vec4 w) {
    return bl_normcdf(bl_zscore(x - vec4(edge), w));
}

vec4 bl_step(float edge, vec4 x, vec4 w) {
    return bl_normcdf(bl_zscore(x - vec4(edge), w));
}

vec3 shade_bl(vec2 p, vec2 dpdx, vec2 dpdy) {
    // band-limited step (line 3) [site 0]
    float _t0 = bl_step(0.0, p.x, sqrt(dpdx.x * dpdx.x + dpdy.x * dpdy.x));
    return vec3(_t0);
}

vec3 shade_bl(vec2 p) {
    return shade_bl(p, dFdx(p), dFdy(p));
}

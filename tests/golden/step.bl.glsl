// Band-limited by bandlimit 0.1.0 from step.glsl
// footprint=jacobian fract=default sigma=1 sites=1/1

// bl_normpdf(z): the standard normal density exp(-z^2 / 2) / sqrt(2 pi).
float bl_normpdf(float z) {
    return 0.39894228040 * exp(-0.5 * z * z);
}

vec2 bl_normpdf(vec2 z) {
    return 0.39894228040 * exp(-0.5 * z * z);
}

vec3 bl_normpdf(vec3 z) {
    return 0.39894228040 * exp(-0.5 * z * z);
}

vec4 bl_normpdf(vec4 z) {
    return 0.39894228040 * exp(-0.5 * z * z);
}

// bl_tailratio(z): (1 - Phi(z)) / phi(z) for z >= 0 as bl_normtail fits it (Abramowitz &
// Stegun 26.2.17): a quintic in t = 1 / (1 + 0.2316419 z), no exp; for helpers that need the
// density and the tail of one z (bl_step_vd).
float bl_tailratio(float z) {
    float t = 1.0 / (1.0 + 0.2316419 * z);
    return t * (0.319381530 + t * (-0.356563782 + t * (1.781477937
        + t * (-1.821255978 + t * 1.330274429))));
}

vec2 bl_tailratio(vec2 z) {
    vec2 t = 1.0 / (1.0 + 0.2316419 * z);
    return t * (0.319381530 + t * (-0.356563782 + t * (1.781477937
        + t * (-1.821255978 + t * 1.330274429))));
}

vec3 bl_tailratio(vec3 z) {
    vec3 t = 1.0 / (1.0 + 0.2316419 * z);
    return t * (0.319381530 + t * (-0.356563782 + t * (1.781477937
        + t * (-1.821255978 + t * 1.330274429))));
}

vec4 bl_tailratio(vec4 z) {
    vec4 t = 1.0 / (1.0 + 0.2316419 * z);
    return t * (0.319381530 + t * (-0.356563782 + t * (1.781477937
        + t * (-1.821255978 + t * 1.330274429))));
}

// bl_normtail(z): the upper tail 1 - Phi(z) of the standard normal for z >= 0, |error| < 3e-7
// in float32 (the formula: 7.5e-8; Abramowitz & Stegun 26.2.17): the density times a quintic
// in t = 1 / (1 + 0.2316419 z) (bl_tailratio), so a tail and bl_normpdf(z) beside it share one
// exp. Absolute accuracy only: a tail multiplied by a large number (bl_kink's |y| Phi(-|z|))
// needs bl_normcdf's relative accuracy.
float bl_normtail(float z) {
    return bl_normpdf(z) * bl_tailratio(z);
}

vec2 bl_normtail(vec2 z) {
    return bl_normpdf(z) * bl_tailratio(z);
}

vec3 bl_normtail(vec3 z) {
    return bl_normpdf(z) * bl_tailratio(z);
}

vec4 bl_normtail(vec4 z) {
    return bl_normpdf(z) * bl_tailratio(z);
}

// bl_cdf(z): the standard normal CDF Phi(z) to |error| < 3e-7 from one bl_normtail: the sign
// picks the tail. Cheaper than bl_normcdf, without its relative accuracy in the lower tail.
float bl_cdf(float z) {
    float q = bl_normtail(abs(z));
    return mix(q, 1.0 - q, bool(step(0.0, z)));
}

vec2 bl_cdf(vec2 z) {
    vec2 q = bl_normtail(abs(z));
    return mix(q, 1.0 - q, bvec2(step(0.0, z)));
}

vec3 bl_cdf(vec3 z) {
    vec3 q = bl_normtail(abs(z));
    return mix(q, 1.0 - q, bvec3(step(0.0, z)));
}

vec4 bl_cdf(vec4 z) {
    vec4 q = bl_normtail(abs(z));
    return mix(q, 1.0 - q, bvec4(step(0.0, z)));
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
    return bl_cdf(bl_zscore(x - float(edge), w));
}

vec2 bl_step(vec2 edge, vec2 x, vec2 w) {
    return bl_cdf(bl_zscore(x - vec2(edge), w));
}

vec2 bl_step(float edge, vec2 x, vec2 w) {
    return bl_cdf(bl_zscore(x - vec2(edge), w));
}

vec3 bl_step(vec3 edge, vec3 x, vec3 w) {
    return bl_cdf(bl_zscore(x - vec3(edge), w));
}

vec3 bl_step(float edge, vec3 x, vec3 w) {
    return bl_cdf(bl_zscore(x - vec3(edge), w));
}

vec4 bl_step(vec4 edge, vec4 x, vec4 w) {
    return bl_cdf(bl_zscore(x - vec4(edge), w));
}

vec4 bl_step(float edge, vec4 x, vec4 w) {
    return bl_cdf(bl_zscore(x - vec4(edge), w));
}

vec3 shade_bl(vec2 p, vec2 dpdx, vec2 dpdy) {
    // band-limited step (line 3) [site 0]
    float _t0 = bl_step(0.0, p.x, sqrt(dpdx.x * dpdx.x + dpdy.x * dpdy.x));
    return vec3(_t0);
}

vec3 shade_bl(vec2 p) {
    return shade_bl(p, dFdx(p), dFdy(p));
}

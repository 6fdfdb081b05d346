// Band-limited by bandlimit 0.1.0 from circles1.glsl
// footprint=jacobian fract=default sigma=1 sites=5/5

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

// bl_fract_moments(x, w): (E[f], E[f^2], E[f^3], E[f^4]) for f = fract(X), X ~ N(x, w^2), in
// one pass: the compiler's variance model needs all four, and they share every normal CDF and
// harmonic (four separate helpers cost about three times as much on llvmpipe). Each component
// equals bl_fract, bl_fract_sq, bl_fract_cube, bl_fract_pow4 (same derivation: truncated normal
// moments at the jumps near u = x - floor(x + 1/2) for w <= 0.2, where
// f^k = X^k - [X >= 1] D_k(X - 1) + [X < 0] D_k(X) + [X < -1] D_k(X + 1) with
// D_k(y) = (y + 1)^k - y^k, the rows of D below; three Fourier harmonics above). Of the jumps
// at -1 and 1 only the nearer counts: the other is at least 1 = 5 w away, a tail under 3e-7;
// and from w = 0.2 up the fourth harmonic is under 3e-7 (q^16, q = exp(-2 pi^2 w^2)).
vec4 bl_fract_moments(float x, float w) {
    float u = x - floor(x + 0.5);
    if (w <= 0.2) {
        float w2 = w * w;
        float u2 = u * u;
        vec4 near = vec4(u, u2 + w2, u * (u2 + 3.0 * w2), u2 * u2 + w2 * (6.0 * u2 + 3.0 * w2));
        // column j holds the coefficient of y^j in D_1 .. D_4
        const mat4 D = mat4(1.0, 1.0, 1.0, 1.0, 0.0, 2.0, 3.0, 4.0, 0.0, 0.0, 3.0, 6.0,
                            0.0, 0.0, 0.0, 4.0);
        float side = u < 0.0 ? -1.0 : 1.0;  // the nearer of the jumps at -1 and 1
        for (int k = 0; k < 2; ++k) {
            float i = float(k) * side;
            float g = i <= 0.0 ? 1.0 : -1.0;  // +1 below a rising jump, -1 above the falling one
            float m = g * (i - u);
            float z = bl_zscore(m, w);
            // Phi(z) and phi(z) from one exp: the tail is phi times its ratio (bl_tailratio)
            float phi = bl_normpdf(z);
            float tail = phi * bl_tailratio(abs(z));
            float t0 = z < 0.0 ? tail : 1.0 - tail;  // E[V^j; V >= 0], V ~ N(m, w^2)
            float t1 = m * t0 + w * phi;
            float t2 = m * t1 + w2 * t0;
            float t3 = m * t2 + 2.0 * w2 * t1;
            near += g * (D * vec4(t0, -g * t1, t2, -g * t3));
        }
        return near;
    }
    float s1 = sin(6.28318530718 * u);
    float c1 = cos(6.28318530718 * u);
    float s2 = 2.0 * s1 * c1;
    float c2 = 2.0 * c1 * c1 - 1.0;
    float s3 = s2 * c1 + c2 * s1;
    float c3 = c2 * c1 - s2 * s1;
    float q = exp(-19.7392088022 * w * w);
    float q4 = q * q * q * q;
    float q9 = q4 * q4 * q;
    return vec4(0.5, 1.0 / 3.0, 0.25, 0.2)
        + q * (vec4(0.0, 0.10132118364, 0.15198177546, 0.17184442052) * c1
               - vec4(0.31830988618, 0.31830988618, 0.26993258453, 0.22155528288) * s1)
        + q4 * (vec4(0.0, 0.02533029591, 0.03799544387, 0.04873572015) * c2
                - vec4(0.15915494309, 0.15915494309, 0.15310778039, 0.14706061768) * s2)
        + q9 * (vec4(0.0, 0.01125790929, 0.01688686394, 0.02213559702) * c3
                - vec4(0.10610329539, 0.10610329539, 0.10431154348, 0.10251979157) * s3);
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
    float _t0 = dpdx.x * 10.0;
    float _t1 = dpdy.x * 10.0;
    vec4 _t2 = bl_fract_moments(p.x * 10.0, sqrt(_t0 * _t0 + _t1 * _t1));
    float _t3 = -_t2.x + _t2.y + 0.25;
    // band-limited square (line 6) [site 1]
    float _t4 = clamp(_t3, 0.0, 0.25);
    float _t5 = dpdx.y * 10.0;
    float _t6 = dpdy.y * 10.0;
    vec4 _t7 = bl_fract_moments(p.y * 10.0, sqrt(_t5 * _t5 + _t6 * _t6));
    float _t8 = -_t7.x + _t7.y + 0.25;
    // band-limited square (line 6) [site 3]
    float _t9 = clamp(_t8, 0.0, 0.25);
    float _t10 = max(-(0.5 * _t2.x) + 1.5 * _t2.y - 2.0 * _t2.z + _t2.w + 0.0625 - _t3 * _t3, 0.0);
    float _t11 = max(-(0.5 * _t7.x) + 1.5 * _t7.y - 2.0 * _t7.z + _t7.w + 0.0625 - _t8 * _t8, 0.0);
    // band-limited step (line 6) [site 4]
    float _t12 = bl_step(_t4 + _t9, 0.2, sqrt(_t10 + _t11));
    return vec3(_t12);
}

vec3 shade_bl(vec2 p) {
    return shade_bl(p, dFdx(p), dFdy(p));
}

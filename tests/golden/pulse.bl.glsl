// Band-limited by bandlimit 0.1.0 from pulse.glsl
// footprint=jacobian fract=default sigma=1 sites=2/2

// bl_maxc(v): the largest component (loop bounds of componentwise series).
float bl_maxc(float v) { return v; }
float bl_maxc(vec2 v) { return max(v.x, v.y); }
float bl_maxc(vec3 v) { return max(max(v.x, v.y), v.z); }
float bl_maxc(vec4 v) { return max(max(v.x, v.y), max(v.z, v.w)); }

// bl_minc(v): the smallest component (with bl_maxc: which regimes of a split helper to compute).
float bl_minc(float v) { return v; }
float bl_minc(vec2 v) { return min(v.x, v.y); }
float bl_minc(vec3 v) { return min(min(v.x, v.y), v.z); }
float bl_minc(vec4 v) { return min(min(v.x, v.y), min(v.z, v.w)); }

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

// bl_fract(x, w): fract(x) band-limited with the exact Gaussian, the default variant. The
// theta-function series converges fast on one side of w = 0.18 or the other: below, the two
// smoothed jumps next to u = fract(x) (u + 1 - Phi(u / w) - Phi((u - 1) / w); the next jumps
// are > 5.5 w away); above, four terms of the Fourier series of Table 1 (the fifth is < 1e-8).
// Each form is computed only when some component needs it (w is coherent across pixels).
float bl_fract(float x, float w) {
    float u = fract(x);
    float near = float(0.0);
    float far = float(0.0);
    if (bl_minc(w) <= 0.18) {
        near = u + 1.0 - bl_normcdf(bl_zscore(u, w)) - bl_normcdf(bl_zscore(u - 1.0, w));
    }
    if (bl_maxc(w) > 0.18) {
        float s1 = sin(6.28318530718 * u);
        float c1 = cos(6.28318530718 * u);
        float s2 = 2.0 * s1 * c1;
        float c2 = 2.0 * c1 * c1 - 1.0;
        float s3 = s2 * c1 + c2 * s1;
        float s4 = 2.0 * s2 * c2;
        float q = exp(-19.7392088022 * w * w);
        float q4 = q * q * q * q;
        float q8 = q4 * q4;
        float series = q * s1 + q4 * s2 / 2.0 + q8 * q * s3 / 3.0 + q8 * q8 * s4 / 4.0;
        far = 0.5 - 0.31830988618 * series;
    }
    return mix(far, near, bool(step(w, float(0.18))));
}

vec2 bl_fract(vec2 x, vec2 w) {
    vec2 u = fract(x);
    vec2 near = vec2(0.0);
    vec2 far = vec2(0.0);
    if (bl_minc(w) <= 0.18) {
        near = u + 1.0 - bl_normcdf(bl_zscore(u, w)) - bl_normcdf(bl_zscore(u - 1.0, w));
    }
    if (bl_maxc(w) > 0.18) {
        vec2 s1 = sin(6.28318530718 * u);
        vec2 c1 = cos(6.28318530718 * u);
        vec2 s2 = 2.0 * s1 * c1;
        vec2 c2 = 2.0 * c1 * c1 - 1.0;
        vec2 s3 = s2 * c1 + c2 * s1;
        vec2 s4 = 2.0 * s2 * c2;
        vec2 q = exp(-19.7392088022 * w * w);
        vec2 q4 = q * q * q * q;
        vec2 q8 = q4 * q4;
        vec2 series = q * s1 + q4 * s2 / 2.0 + q8 * q * s3 / 3.0 + q8 * q8 * s4 / 4.0;
        far = 0.5 - 0.31830988618 * series;
    }
    return mix(far, near, bvec2(step(w, vec2(0.18))));
}

vec3 bl_fract(vec3 x, vec3 w) {
    vec3 u = fract(x);
    vec3 near = vec3(0.0);
    vec3 far = vec3(0.0);
    if (bl_minc(w) <= 0.18) {
        near = u + 1.0 - bl_normcdf(bl_zscore(u, w)) - bl_normcdf(bl_zscore(u - 1.0, w));
    }
    if (bl_maxc(w) > 0.18) {
        vec3 s1 = sin(6.28318530718 * u);
        vec3 c1 = cos(6.28318530718 * u);
        vec3 s2 = 2.0 * s1 * c1;
        vec3 c2 = 2.0 * c1 * c1 - 1.0;
        vec3 s3 = s2 * c1 + c2 * s1;
        vec3 s4 = 2.0 * s2 * c2;
        vec3 q = exp(-19.7392088022 * w * w);
        vec3 q4 = q * q * q * q;
        vec3 q8 = q4 * q4;
        vec3 series = q * s1 + q4 * s2 / 2.0 + q8 * q * s3 / 3.0 + q8 * q8 * s4 / 4.0;
        far = 0.5 - 0.31830988618 * series;
    }
    return mix(far, near, bvec3(step(w, vec3(0.18))));
}

vec4 bl_fract(vec4 x, vec4 w) {
    vec4 u = fract(x);
    vec4 near = vec4(0.0);
    vec4 far = vec4(0.0);
    if (bl_minc(w) <= 0.18) {
        near = u + 1.0 - bl_normcdf(bl_zscore(u, w)) - bl_normcdf(bl_zscore(u - 1.0, w));
    }
    if (bl_maxc(w) > 0.18) {
        vec4 s1 = sin(6.28318530718 * u);
        vec4 c1 = cos(6.28318530718 * u);
        vec4 s2 = 2.0 * s1 * c1;
        vec4 c2 = 2.0 * c1 * c1 - 1.0;
        vec4 s3 = s2 * c1 + c2 * s1;
        vec4 s4 = 2.0 * s2 * c2;
        vec4 q = exp(-19.7392088022 * w * w);
        vec4 q4 = q * q * q * q;
        vec4 q8 = q4 * q4;
        vec4 series = q * s1 + q4 * s2 / 2.0 + q8 * q * s3 / 3.0 + q8 * q8 * s4 / 4.0;
        far = 0.5 - 0.31830988618 * series;
    }
    return mix(far, near, bvec4(step(w, vec4(0.18))));
}

// bl_pulsetrain(x, c, w): the composite step(fract(x), c) band-limited: 1 on [k, k + c) of
// each period. It equals floor(x) - floor(x - c) = c - fract(x) + fract(x - c) for c in
// [0, 1] (c is clamped there; outside, the pattern is constant), so it is exact with two
// band-limited fracts of the reduced argument. step(c, fract(x)) is 1 - this.
float bl_pulsetrain(float x, float c, float w) {
    float cc = clamp(float(c), 0.0, 1.0);
    float u = fract(x);
    return cc - bl_fract(u, w) + bl_fract(u - cc, w);
}

vec2 bl_pulsetrain(vec2 x, vec2 c, vec2 w) {
    vec2 cc = clamp(vec2(c), 0.0, 1.0);
    vec2 u = fract(x);
    return cc - bl_fract(u, w) + bl_fract(u - cc, w);
}

vec2 bl_pulsetrain(vec2 x, float c, vec2 w) {
    vec2 cc = clamp(vec2(c), 0.0, 1.0);
    vec2 u = fract(x);
    return cc - bl_fract(u, w) + bl_fract(u - cc, w);
}

vec3 bl_pulsetrain(vec3 x, vec3 c, vec3 w) {
    vec3 cc = clamp(vec3(c), 0.0, 1.0);
    vec3 u = fract(x);
    return cc - bl_fract(u, w) + bl_fract(u - cc, w);
}

vec3 bl_pulsetrain(vec3 x, float c, vec3 w) {
    vec3 cc = clamp(vec3(c), 0.0, 1.0);
    vec3 u = fract(x);
    return cc - bl_fract(u, w) + bl_fract(u - cc, w);
}

vec4 bl_pulsetrain(vec4 x, vec4 c, vec4 w) {
    vec4 cc = clamp(vec4(c), 0.0, 1.0);
    vec4 u = fract(x);
    return cc - bl_fract(u, w) + bl_fract(u - cc, w);
}

vec4 bl_pulsetrain(vec4 x, float c, vec4 w) {
    vec4 cc = clamp(vec4(c), 0.0, 1.0);
    vec4 u = fract(x);
    return cc - bl_fract(u, w) + bl_fract(u - cc, w);
}

vec3 shade_bl(vec2 p, vec2 dpdx, vec2 dpdy) {
    // band-limited step (line 4) [site 1]
    float _t0 = bl_pulsetrain(p.x - 0.25, 0.5, sqrt(dpdx.x * dpdx.x + dpdy.x * dpdy.x));
    return vec3(_t0);
}

vec3 shade_bl(vec2 p) {
    return shade_bl(p, dFdx(p), dFdy(p));
}

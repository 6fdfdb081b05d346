// Band-limited by bandlimit 0.1.0 from pulse.glsl
// footprint=jacobian fract=default sigma=1 sites=2/2

// bl_fract_far(u, w): the exact Gaussian fract for w > 0.18 (the large-w regime of bl_fract):
// four terms of the Fourier series of Table 1, 1/2 - sum_n e^(-2 pi^2 n^2 w^2) sin(2 pi n u) /
// (pi n) (the fifth is < 1e-8); the harmonics by the angle-sum identities (one sin, one cos).
float bl_fract_far(float u, float w) {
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
    return 0.5 - 0.31830988618 * series;
}

vec2 bl_fract_far(vec2 u, vec2 w) {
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
    return 0.5 - 0.31830988618 * series;
}

vec3 bl_fract_far(vec3 u, vec3 w) {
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
    return 0.5 - 0.31830988618 * series;
}

vec4 bl_fract_far(vec4 u, vec4 w) {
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
    return 0.5 - 0.31830988618 * series;
}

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

// bl_fract_near(u, w): the exact Gaussian fract of u in [0, 1) for w <= 0.18 (the small-w
// regime of bl_fract): the two smoothed jumps beside u, u + Q(u / w) - Q((1 - u) / w) with
// Q = 1 - Phi; both z are >= 0, so no sign handling, and one 1/w for both (the next jumps are
// > 5.5 w away).
float bl_fract_near(float u, float w) {
    float iw = 1.0 / max(w, float(1e-30));
    return u + bl_normtail(min(u * iw, 30.0)) - bl_normtail(min((1.0 - u) * iw, 30.0));
}

vec2 bl_fract_near(vec2 u, vec2 w) {
    vec2 iw = 1.0 / max(w, vec2(1e-30));
    return u + bl_normtail(min(u * iw, 30.0)) - bl_normtail(min((1.0 - u) * iw, 30.0));
}

vec3 bl_fract_near(vec3 u, vec3 w) {
    vec3 iw = 1.0 / max(w, vec3(1e-30));
    return u + bl_normtail(min(u * iw, 30.0)) - bl_normtail(min((1.0 - u) * iw, 30.0));
}

vec4 bl_fract_near(vec4 u, vec4 w) {
    vec4 iw = 1.0 / max(w, vec4(1e-30));
    return u + bl_normtail(min(u * iw, 30.0)) - bl_normtail(min((1.0 - u) * iw, 30.0));
}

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

// bl_fract(x, w): fract(x) band-limited with the exact Gaussian, the default variant. The
// theta-function series converges fast on one side of w = 0.18 or the other: below, the two
// smoothed jumps next to u = fract(x) (bl_fract_near); above, four terms of the Fourier series
// of Table 1 (bl_fract_far). One branch picks the regime; a vector whose components straddle
// the switch computes both and picks per component.
float bl_fract(float x, float w) {
    float u = fract(x);
    if (bl_maxc(w) <= 0.18) {
        return bl_fract_near(u, w);
    }
    return bl_fract_far(u, w);
}

vec2 bl_fract(vec2 x, vec2 w) {
    vec2 u = fract(x);
    if (bl_maxc(w) <= 0.18) {
        return bl_fract_near(u, w);
    }
    if (bl_minc(w) > 0.18) {
        return bl_fract_far(u, w);
    }
    return mix(bl_fract_far(u, w), bl_fract_near(u, w), bvec2(step(w, vec2(0.18))));
}

vec3 bl_fract(vec3 x, vec3 w) {
    vec3 u = fract(x);
    if (bl_maxc(w) <= 0.18) {
        return bl_fract_near(u, w);
    }
    if (bl_minc(w) > 0.18) {
        return bl_fract_far(u, w);
    }
    return mix(bl_fract_far(u, w), bl_fract_near(u, w), bvec3(step(w, vec3(0.18))));
}

vec4 bl_fract(vec4 x, vec4 w) {
    vec4 u = fract(x);
    if (bl_maxc(w) <= 0.18) {
        return bl_fract_near(u, w);
    }
    if (bl_minc(w) > 0.18) {
        return bl_fract_far(u, w);
    }
    return mix(bl_fract_far(u, w), bl_fract_near(u, w), bvec4(step(w, vec4(0.18))));
}

// bl_pulsetrain(x, c, w): the composite step(fract(x), c) band-limited: 1 on [k, k + c) of
// each period. It equals floor(x) - floor(x - c) = c - fract(x) + fract(x - c) for c in
// [0, 1] (c is clamped there; outside, the pattern is constant), so it is exact with two
// band-limited fracts of the reduced arguments u = fract(x), v = fract(u - c), both in one
// regime of bl_fract (one branch). step(c, fract(x)) is 1 - this.
float bl_pulsetrain(float x, float c, float w) {
    float cc = clamp(float(c), 0.0, 1.0);
    float u = fract(x);
    float v = fract(u - cc);
    if (bl_maxc(w) <= 0.18) {
        return cc - bl_fract_near(u, w) + bl_fract_near(v, w);
    }
    return cc - bl_fract_far(u, w) + bl_fract_far(v, w);
}

vec2 bl_pulsetrain(vec2 x, vec2 c, vec2 w) {
    vec2 cc = clamp(vec2(c), 0.0, 1.0);
    vec2 u = fract(x);
    vec2 v = fract(u - cc);
    if (bl_maxc(w) <= 0.18) {
        return cc - bl_fract_near(u, w) + bl_fract_near(v, w);
    }
    return cc - bl_fract(u, w) + bl_fract(v, w);
}

vec2 bl_pulsetrain(vec2 x, float c, vec2 w) {
    vec2 cc = clamp(vec2(c), 0.0, 1.0);
    vec2 u = fract(x);
    vec2 v = fract(u - cc);
    if (bl_maxc(w) <= 0.18) {
        return cc - bl_fract_near(u, w) + bl_fract_near(v, w);
    }
    return cc - bl_fract(u, w) + bl_fract(v, w);
}

vec3 bl_pulsetrain(vec3 x, vec3 c, vec3 w) {
    vec3 cc = clamp(vec3(c), 0.0, 1.0);
    vec3 u = fract(x);
    vec3 v = fract(u - cc);
    if (bl_maxc(w) <= 0.18) {
        return cc - bl_fract_near(u, w) + bl_fract_near(v, w);
    }
    return cc - bl_fract(u, w) + bl_fract(v, w);
}

vec3 bl_pulsetrain(vec3 x, float c, vec3 w) {
    vec3 cc = clamp(vec3(c), 0.0, 1.0);
    vec3 u = fract(x);
    vec3 v = fract(u - cc);
    if (bl_maxc(w) <= 0.18) {
        return cc - bl_fract_near(u, w) + bl_fract_near(v, w);
    }
    return cc - bl_fract(u, w) + bl_fract(v, w);
}

vec4 bl_pulsetrain(vec4 x, vec4 c, vec4 w) {
    vec4 cc = clamp(vec4(c), 0.0, 1.0);
    vec4 u = fract(x);
    vec4 v = fract(u - cc);
    if (bl_maxc(w) <= 0.18) {
        return cc - bl_fract_near(u, w) + bl_fract_near(v, w);
    }
    return cc - bl_fract(u, w) + bl_fract(v, w);
}

vec4 bl_pulsetrain(vec4 x, float c, vec4 w) {
    vec4 cc = clamp(vec4(c), 0.0, 1.0);
    vec4 u = fract(x);
    vec4 v = fract(u - cc);
    if (bl_maxc(w) <= 0.18) {
        return cc - bl_fract_near(u, w) + bl_fract_near(v, w);
    }
    return cc - bl_fract(u, w) + bl_fract(v, w);
}

vec3 shade_bl(vec2 p, vec2 dpdx, vec2 dpdy) {
    // band-limited step (line 4) [site 1]
    float _t0 = bl_pulsetrain(p.x - 0.25, 0.5, sqrt(dpdx.x * dpdx.x + dpdy.x * dpdy.x));
    return vec3(_t0);
}

vec3 shade_bl(vec2 p) {
    return shade_bl(p, dFdx(p), dFdy(p));
}

// Band-limited by bandlimit 0.1.0 from checker1.glsl
// footprint=jacobian fract=default sigma=1 sites=6/6

// bl_comb_far(u, w): the smoothed Dirac comb for w > 0.18: 1 + 2 sum_n e^(-2 pi^2 n^2 w^2)
// cos(2 pi n u), four terms (with bl_fract_far's cos and exp where both are computed).
float bl_comb_far(float u, float w) {
    float c1 = cos(6.28318530718 * u);
    float c2 = 2.0 * c1 * c1 - 1.0;
    float c3 = 2.0 * c2 * c1 - c1;
    float c4 = 2.0 * c2 * c2 - 1.0;
    float q = exp(-19.7392088022 * w * w);
    float q4 = q * q * q * q;
    float q8 = q4 * q4;
    return 1.0 + 2.0 * (q * c1 + q4 * c2 + q8 * q * c3 + q8 * q8 * c4);
}

vec2 bl_comb_far(vec2 u, vec2 w) {
    vec2 c1 = cos(6.28318530718 * u);
    vec2 c2 = 2.0 * c1 * c1 - 1.0;
    vec2 c3 = 2.0 * c2 * c1 - c1;
    vec2 c4 = 2.0 * c2 * c2 - 1.0;
    vec2 q = exp(-19.7392088022 * w * w);
    vec2 q4 = q * q * q * q;
    vec2 q8 = q4 * q4;
    return 1.0 + 2.0 * (q * c1 + q4 * c2 + q8 * q * c3 + q8 * q8 * c4);
}

vec3 bl_comb_far(vec3 u, vec3 w) {
    vec3 c1 = cos(6.28318530718 * u);
    vec3 c2 = 2.0 * c1 * c1 - 1.0;
    vec3 c3 = 2.0 * c2 * c1 - c1;
    vec3 c4 = 2.0 * c2 * c2 - 1.0;
    vec3 q = exp(-19.7392088022 * w * w);
    vec3 q4 = q * q * q * q;
    vec3 q8 = q4 * q4;
    return 1.0 + 2.0 * (q * c1 + q4 * c2 + q8 * q * c3 + q8 * q8 * c4);
}

vec4 bl_comb_far(vec4 u, vec4 w) {
    vec4 c1 = cos(6.28318530718 * u);
    vec4 c2 = 2.0 * c1 * c1 - 1.0;
    vec4 c3 = 2.0 * c2 * c1 - c1;
    vec4 c4 = 2.0 * c2 * c2 - 1.0;
    vec4 q = exp(-19.7392088022 * w * w);
    vec4 q4 = q * q * q * q;
    vec4 q8 = q4 * q4;
    return 1.0 + 2.0 * (q * c1 + q4 * c2 + q8 * q * c3 + q8 * q8 * c4);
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

// bl_comb_near(u, w): the smoothed Dirac comb at u in [0, 1) for w <= 0.18: the two densities
// beside u, (phi(u / w) + phi((1 - u) / w)) / w, on the z of bl_fract_near (one exp each,
// shared with its tails where both are computed).
float bl_comb_near(float u, float w) {
    float iw = 1.0 / max(w, float(1e-30));
    return (bl_normpdf(min(u * iw, 30.0)) + bl_normpdf(min((1.0 - u) * iw, 30.0))) * iw;
}

vec2 bl_comb_near(vec2 u, vec2 w) {
    vec2 iw = 1.0 / max(w, vec2(1e-30));
    return (bl_normpdf(min(u * iw, 30.0)) + bl_normpdf(min((1.0 - u) * iw, 30.0))) * iw;
}

vec3 bl_comb_near(vec3 u, vec3 w) {
    vec3 iw = 1.0 / max(w, vec3(1e-30));
    return (bl_normpdf(min(u * iw, 30.0)) + bl_normpdf(min((1.0 - u) * iw, 30.0))) * iw;
}

vec4 bl_comb_near(vec4 u, vec4 w) {
    vec4 iw = 1.0 / max(w, vec4(1e-30));
    return (bl_normpdf(min(u * iw, 30.0)) + bl_normpdf(min((1.0 - u) * iw, 30.0))) * iw;
}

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

// bl_fract_vd(x, w): (bl_fract(x, w), bl_fract_dx(x, w)) from one call: one branch, and the
// regime's shared work (the z's and exps of the near form, the sin, cos and exp of the far
// one) computed once, so a covariance term's slope costs no second evaluation.
vec2 bl_fract_vd(float x, float w) {
    float u = fract(x);
    if (w <= 0.18) {
        return vec2(bl_fract_near(u, w), 1.0 - bl_comb_near(u, w));
    }
    return vec2(bl_fract_far(u, w), 1.0 - bl_comb_far(u, w));
}

// bl_floor_vd(x, w): (bl_floor(x, w), bl_floor_dx(x, w)) from one bl_fract_vd.
vec2 bl_floor_vd(float x, float w) {
    vec2 f = bl_fract_vd(x, w);
    return vec2(x - f.x, 1.0 - f.y);
}

vec3 shade_bl(vec2 p, vec2 dpdx, vec2 dpdy) {
    float _t0 = sqrt(dpdx.x * dpdx.x + dpdy.x * dpdy.x);
    vec2 _t1 = bl_floor_vd(p.x + 0.5, _t0);
    // band-limited floor (line 4) [site 0]
    float _t2 = _t1.x;
    vec2 _t3 = bl_floor_vd(p.x, _t0);
    // band-limited floor (line 4) [site 1]
    float _t4 = _t3.x;
    float ss = _t2 - _t4;
    float _t5 = sqrt(dpdx.y * dpdx.y + dpdy.y * dpdy.y);
    vec2 _t6 = bl_floor_vd(p.y + 0.5, _t5);
    // band-limited floor (line 5) [site 2]
    float _t7 = _t6.x;
    vec2 _t8 = bl_floor_vd(p.y, _t5);
    // band-limited floor (line 5) [site 3]
    float _t9 = _t8.x;
    float tt = _t7 - _t9;
    float _t10 = _t1.y * dpdx.x + (-(_t3.y * dpdx.x));
    float _t11 = _t6.y * dpdx.y + (-(_t8.y * dpdx.y));
    float _t12 = _t1.y * dpdy.x + (-(_t3.y * dpdy.x));
    float _t13 = _t6.y * dpdy.y + (-(_t8.y * dpdy.y));
    // band-limited product (line 6) [site 4]
    float _t14 = ss * tt + (_t10 * _t11 + _t12 * _t13);
    // band-limited product (line 6) [site 5]
    float _t15 = (1.0 - ss) * (1.0 - tt) + (-_t10 * (-_t11) + (-_t12 * (-_t13)));
    return vec3(_t14 + _t15);
}

vec3 shade_bl(vec2 p) {
    return shade_bl(p, dFdx(p), dFdy(p));
}

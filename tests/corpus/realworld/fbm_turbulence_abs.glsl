// fbm_turbulence_abs: turbulence, a sum of |gradient noise| octaves (creases at the zeros).
// entry: vec3 shade(vec2 p)
// licence: MIT (bandlimit authors)
float h(vec2 p) {
    return fract(sin(dot(p, vec2(12.9898, 78.233))) * 43758.5453);
}

float gn(vec2 p) {
    vec2 i = floor(p);
    vec2 f = fract(p);
    vec2 u = f * f * (3.0 - 2.0 * f);
    float a = h(i) * 6.2831853;
    float b = h(i + vec2(1.0, 0.0)) * 6.2831853;
    float c = h(i + vec2(0.0, 1.0)) * 6.2831853;
    float d = h(i + vec2(1.0, 1.0)) * 6.2831853;
    float na = dot(vec2(cos(a), sin(a)), f);
    float nb = dot(vec2(cos(b), sin(b)), f - vec2(1.0, 0.0));
    float nc = dot(vec2(cos(c), sin(c)), f - vec2(0.0, 1.0));
    float nd = dot(vec2(cos(d), sin(d)), f - vec2(1.0, 1.0));
    return mix(mix(na, nb, u.x), mix(nc, nd, u.x), u.y);
}

vec3 shade(vec2 p) {
    float t = 0.0;
    float amp = 1.0;
    for (int i = 0; i < 5; i++) {
        t += amp * abs(gn(p));
        p *= 2.0;
        amp *= 0.5;
    }
    return vec3(t, t * 0.7, t * 0.4);
}

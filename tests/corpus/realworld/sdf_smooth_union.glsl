// sdf_smooth_union: the polynomial smooth minimum (clamp + mix) blending three discs.
// entry: vec3 shade(vec2 p)
// licence: MIT (bandlimit authors)
float smin(float a, float b, float k) {
    float h = clamp(0.5 + 0.5 * (b - a) / k, 0.0, 1.0);
    return mix(b, a, h) - k * h * (1.0 - h);
}

vec3 shade(vec2 p) {
    vec2 q = fract(p / 4.0) * 4.0 - 2.0;
    float d1 = length(q - vec2(-0.6, 0.0)) - 0.5;
    float d2 = length(q - vec2(0.6, 0.2)) - 0.4;
    float d3 = length(q - vec2(0.0, -0.7)) - 0.3;
    float d = smin(smin(d1, d2, 0.4), d3, 0.3);
    vec3 col = d < 0.0 ? vec3(0.2, 0.8, 0.5) : vec3(0.95);
    col *= 0.7 + 0.3 * sin(40.0 * d);
    return col;
}

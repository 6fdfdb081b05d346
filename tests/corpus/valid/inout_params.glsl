// inout_params: functions with `out` and `inout` parameters (polar split, in-place warp)
// and a void helper.
void polar(in vec2 v, out float radius, out float angle) {
    radius = length(v);
    angle = atan(v.y, v.x);
}

void warp(inout vec2 v, float amount) {
    v += amount * vec2(sin(v.y * 2.0), cos(v.x * 2.0));
}

vec3 shade(vec2 p) {
    vec2 q = p - vec2(4.0);
    warp(q, 0.2);
    float r;
    float a;
    polar(q + vec2(0.013, 0.007), r, a);
    float spokes = 0.5 + 0.5 * cos(a * 6.0);
    float rings = 0.5 + 0.5 * sin(r * 3.0);
    return vec3(spokes, rings, spokes * rings);
}

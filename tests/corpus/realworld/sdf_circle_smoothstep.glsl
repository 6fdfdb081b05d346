// sdf_circle_smoothstep: a disc from length() with a smoothstep edge, repeated with fract.
// entry: vec3 shade(vec2 p)
// licence: MIT (bandlimit authors)
float sdCircle(vec2 p, float r) {
    return length(p) - r;
}

vec3 shade(vec2 p) {
    vec2 q = fract(p * 0.5) - 0.5;
    float d = sdCircle(q, 0.3);
    float fill = 1.0 - smoothstep(0.0, 0.01, d);
    return mix(vec3(0.12, 0.14, 0.2), vec3(0.95, 0.75, 0.3), fill);
}

// wood_rings: concentric growth rings with a wobble; user uniform u_scale, sin, length,
// fract and pow for ring sharpness.
uniform float u_scale;

vec3 shade(vec2 p) {
    vec2 q = p * u_scale * 0.25;
    float wobble = 0.15 * sin(q.y * 3.0 + sin(q.x * 1.7));
    float rings = fract(length(q) * 2.0 + wobble);
    float grain = pow(rings, 3.0);
    vec3 light = vec3(0.78, 0.56, 0.32);
    vec3 dark = vec3(0.45, 0.27, 0.12);
    return mix(light, dark, grain);
}

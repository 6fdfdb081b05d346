// three_checker.glsl in shade(vec2 p) form, on the plane (whose normal is +z).
vec3 shade(vec2 p) {
    vec2 q = p * 8.0;
    float c = mod(floor(q.x) + floor(q.y), 2.0);
    float light = 0.75 + 0.25 * normalize(vec3(0.0, 0.0, 1.0)).z;
    return mix(vec3(0.1, 0.1, 0.3), vec3(0.9, 0.8, 0.6), c) * light;
}

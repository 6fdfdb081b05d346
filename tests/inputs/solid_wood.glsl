// Solid wood: rings around the z axis, sharpened with smoothstep, per-ring grain.
vec3 shade(vec3 p) {
    float r = length(p.xy) * 24.0 + 0.6 * sin(5.0 * p.z);
    float ring = fract(r);
    float dark = smoothstep(0.0, 0.12, ring) * (1.0 - smoothstep(0.55, 0.7, ring));
    return mix(vec3(0.45, 0.25, 0.1), vec3(0.8, 0.6, 0.35), dark);
}

// palette_mix_chain: a four-stop gradient as a chain of mix() with smoothstep weights.
// entry: vec3 shade(vec2 p)
// licence: MIT (bandlimit authors)
vec3 shade(vec2 p) {
    float t = fract(p.x * 0.25 + 0.1 * sin(p.y));
    vec3 c = mix(vec3(0.1, 0.0, 0.2), vec3(0.8, 0.1, 0.3), smoothstep(0.0, 0.33, t));
    c = mix(c, vec3(1.0, 0.6, 0.1), smoothstep(0.33, 0.66, t));
    c = mix(c, vec3(1.0, 1.0, 0.8), smoothstep(0.66, 1.0, t));
    return c;
}

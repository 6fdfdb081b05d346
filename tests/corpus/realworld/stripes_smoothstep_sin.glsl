// stripes_smoothstep_sin: crisp stripes from smoothstep(-w, w, sin(x)) (a narrow soft threshold).
// entry: vec3 shade(vec2 p)
// licence: MIT (bandlimit authors)
vec3 shade(vec2 p) {
    float v = sin(p.y * 9.0 + 2.0 * sin(p.x * 0.7));
    float s = smoothstep(-0.05, 0.05, v);
    return vec3(s * 0.9, 0.3 + 0.4 * s, 0.5);
}

// dither_hash_threshold: white-noise dithering: a gradient compared with a per-cell hash.
// entry: vec3 shade(vec2 p)
// licence: MIT (bandlimit authors)
vec3 shade(vec2 p) {
    vec2 cell = floor(p * 16.0);
    float n = fract(sin(dot(cell, vec2(12.9898, 78.233))) * 43758.5453);
    float tone = fract(p.x * 0.125);
    return vec3(step(n, tone));
}

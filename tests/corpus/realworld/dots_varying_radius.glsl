// dots_varying_radius: a dot grid whose radius grows along x (a gradient of dots).
// entry: vec3 shade(vec2 p)
// licence: MIT (bandlimit authors)
vec3 shade(vec2 p) {
    vec2 cell = floor(p * 2.0);
    vec2 f = fract(p * 2.0) - 0.5;
    float r = 0.05 + 0.4 * fract(cell.x / 8.0);
    float d = length(f);
    float a = 1.0 - smoothstep(r, r + 0.01, d);
    return vec3(a);
}

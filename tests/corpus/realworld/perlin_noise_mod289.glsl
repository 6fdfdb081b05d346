// perlin_noise_mod289: classic 2D Perlin noise with the webgl-noise style hash: lattice indices
// reduced with mod289, hashed by permute(x) = mod289((34x + 1) x), gradient angle from the hash.
// entry: vec3 shade(vec2 p)
// licence: MIT (bandlimit authors)
vec4 mod289(vec4 x) {
    return x - floor(x * (1.0 / 289.0)) * 289.0;
}

vec4 permute(vec4 x) {
    return mod289(((x * 34.0) + 1.0) * x);
}

vec2 fade(vec2 t) {
    return t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
}

float perlin(vec2 p) {
    vec4 ix = floor(p.xxxx) + vec4(0.0, 1.0, 0.0, 1.0);
    vec4 iy = floor(p.yyyy) + vec4(0.0, 0.0, 1.0, 1.0);
    vec4 fx = fract(p.xxxx) - vec4(0.0, 1.0, 0.0, 1.0);
    vec4 fy = fract(p.yyyy) - vec4(0.0, 0.0, 1.0, 1.0);
    vec4 h = permute(permute(mod289(ix)) + mod289(iy));
    vec4 ang = h * (6.2831853 / 289.0);
    vec4 dots = cos(ang) * fx + sin(ang) * fy;
    vec2 u = fade(fract(p));
    vec2 lo = mix(dots.xz, dots.yw, u.x);
    return mix(lo.x, lo.y, u.y);
}

vec3 shade(vec2 p) {
    float n = perlin(p * 3.0);
    return vec3(0.5 + 0.6 * n);
}

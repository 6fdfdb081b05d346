// polar_tiling_sectors: a polar grid: mod() on the angle and fract() on the radius, cell colour by
// parity of the two cell indices.
// entry: vec3 shade(vec2 p)
// licence: MIT (bandlimit authors)
vec3 shade(vec2 p) {
    vec2 q = p - vec2(4.0, 4.0);
    float a = atan(q.y, q.x) / 6.2831853 + 0.5;
    float r = length(q);
    float sector = floor(a * 16.0);
    float band = floor(r * 2.0);
    float k = mod(sector + band, 2.0);
    vec2 local = vec2(fract(a * 16.0), fract(r * 2.0));
    float edge = step(0.08, local.x) * step(0.08, local.y);
    return vec3(0.2 + 0.6 * k) * edge + vec3(0.1, 0.0, 0.0) * (1.0 - edge);
}

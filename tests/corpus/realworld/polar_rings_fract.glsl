// polar_rings_fract: concentric rings, fract(length(p) * k) thresholded, with a tint per ring.
// entry: vec3 shade(vec2 p)
// licence: MIT (bandlimit authors)
vec3 shade(vec2 p) {
    float r = length(p - vec2(2.0, 1.0));
    float k = fract(r * 1.5);
    float ring = floor(r * 1.5);
    vec3 tint = vec3(0.5) + 0.5 * sin(vec3(ring, ring + 2.0, ring + 4.0) * 0.7);
    return k > 0.5 ? tint : vec3(0.05);
}

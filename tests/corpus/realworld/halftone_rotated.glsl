// halftone_rotated: a halftone screen at 45 degrees: rotate, tile, compare distance to a tone.
// entry: vec3 shade(vec2 p)
// licence: MIT (bandlimit authors)
vec3 shade(vec2 p) {
    float a = 0.785398;
    mat2 r = mat2(cos(a), sin(a), -sin(a), cos(a));
    vec2 q = r * p * 3.0;
    float tone = clamp(0.5 + 0.3 * sin(p.x * 0.5) + 0.2 * cos(p.y * 0.3), 0.0, 1.0);
    float d = length(fract(q) - 0.5);
    float dot_ = step(d, 0.7 * sqrt(tone));
    return vec3(1.0 - dot_) * vec3(1.0, 0.98, 0.9) + dot_ * vec3(0.05, 0.1, 0.3);
}

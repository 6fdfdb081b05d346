// zigzag_sawtooth_stripes: stripes bent by a sawtooth, sin() of (y + fract(x)).
// entry: vec3 shade(vec2 p)
// licence: MIT (bandlimit authors)
vec3 shade(vec2 p) {
    float saw = fract(p.x * 0.5);
    float v = sin((p.y + saw) * 6.2831853 * 2.0);
    float s = step(0.0, v);
    return vec3(0.2 + 0.6 * s, 0.2, 0.5 - 0.3 * s);
}

// warp_sin_distort: a checkerboard under a sin() domain distortion (p += a sin(k p.yx)).
// entry: vec3 shade(vec2 p)
// licence: MIT (bandlimit authors)
vec3 shade(vec2 p) {
    vec2 q = p;
    q += 0.3 * sin(q.yx * 1.7 + vec2(0.0, 1.3));
    q += 0.2 * sin(q.yx * 3.1 + vec2(2.1, 0.4));
    vec2 c = floor(q * 2.0);
    float k = mod(c.x + c.y, 2.0);
    return vec3(0.1 + 0.8 * k);
}

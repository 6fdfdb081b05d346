// checker_sign_sin: the checkerboard as sign(sin(x) * sin(y)).
// entry: vec3 shade(vec2 p)
// licence: MIT (bandlimit authors)
vec3 shade(vec2 p) {
    float s = sign(sin(p.x * 3.14159265) * sin(p.y * 3.14159265));
    return vec3(0.5 + 0.4 * s);
}

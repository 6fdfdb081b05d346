// fuzz regression: random_program(10), reduced by hand; failed with `crash` before the fix
// reduced:  the front end raised IndexError (a traceback, not a diagnostic): swizzling a
//           broadcast constructor `vec3(x).zx` folded as if it had one argument per component
// original: 9 of the first 100 seeds crashed this way (seeds 10, 16, 21, 37, ...); fixed in
//           ir/build.py `swizzle` (a broadcast has a single argument)
vec3 shade(vec2 p) {
    vec2 a = vec3(p.x).zx;
    float b = (vec3(p.y).zx).x;
    return vec3(a, b);
}

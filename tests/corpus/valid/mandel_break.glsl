// mandel_break: a small Mandelbrot iteration (24 steps) with complex squaring through
// swizzles and an escape `break`, smooth-ish colouring by iteration count.
vec3 shade(vec2 p) {
    vec2 c = (p - vec2(5.0, 4.0)) / 3.0;
    vec2 z = vec2(0.0);
    float n = 0.0;
    for (int i = 0; i < 24; i++) {
        z = vec2(z.x * z.x - z.y * z.y, 2.0 * z.x * z.y) + c;
        if (dot(z, z) > 16.0) {
            break;
        }
        n += 1.0;
    }
    float t = n / 24.0;
    return vec3(t, t * t, sqrt(t));
}

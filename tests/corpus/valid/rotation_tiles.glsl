// rotation_tiles: per-tile rotation with mat2, matrix * vector, vector * matrix, matrix *
// matrix, and a mat2 built from column vectors.
mat2 rotate(float a) {
    float c = cos(a);
    float s = sin(a);
    return mat2(vec2(c, s), vec2(-s, c));
}

vec3 shade(vec2 p) {
    vec2 id = floor(p);
    vec2 q = fract(p) - 0.5;
    mat2 m = rotate(id.x * 0.4 + id.y * 0.9);
    mat2 twice = m * m;
    vec2 a = m * q;
    vec2 b = q * twice;
    float bar = step(abs(a.x), 0.08) + step(abs(b.y), 0.05);
    return vec3(min(bar, 1.0), 0.3 + 0.2 * a.y, 0.5);
}

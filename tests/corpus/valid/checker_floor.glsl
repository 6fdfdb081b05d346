// checker_floor: a checkerboard built only from floor() differences and products
// (shade entry returning vec3, float arithmetic, a user-named local per axis).
vec3 shade(vec2 p) {
    float a = floor(p.x + 0.5) - floor(p.x);
    float b = floor(p.y + 0.5) - floor(p.y);
    float checker = a * b + (1.0 - a) * (1.0 - b);
    return vec3(0.15) + vec3(0.7, 0.65, 0.6) * checker;
}

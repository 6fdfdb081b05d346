// polar_flower: a flower in polar coordinates with atan(y, x), cos-modulated radius, a user
// function with a default-in parameter, and float return.
float petals(float angle, float count) {
    return 0.3 + 0.15 * cos(angle * count) + 0.05 * cos(angle * count * 3.0);
}

float shade(vec2 p) {
    vec2 c = fract(p / 4.0) * 2.0 - 1.0;
    float a = atan(c.y, c.x + 0.0001);
    float r = length(c);
    float outline = abs(r - petals(a, 5.0));
    return 1.0 - smoothstep(0.0, 0.06, outline) + 0.3 * step(r, 0.1);
}

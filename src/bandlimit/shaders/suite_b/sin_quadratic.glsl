// sin_quadratic — Yang & Barnes 2018 §4 (RGB): a non-stationary chirp, k = fract(0.2 sin(X + Y)
// + 0.003 (aX² + bY² + cXY)) with their coefficients at time t = 0 (a = 3.01, b = c = 0.01),
// between white and blue, with the diffuse term and a gated specular lobe (exponent 25).
vec3 shade(vec2 p) {
    vec2 X = p * 20.0;
    vec3 L = normalize(vec3(0.3, 0.8, 1.0));
    float LN = L.z;
    vec3 R = 2.0 * LN * vec3(0.0, 0.0, 1.0) - L;
    vec3 V = normalize(vec3(-X, 50.0));
    float spec = pow(max(dot(R, V), 0.0), 25.0);
    float x = X.x;
    float y = X.y + 55.0;
    float a = 3.01;
    float b = 0.01;
    float c = 0.01;
    float k = fract(0.2 * sin(x + y) + 0.003 * (a * x * x + b * y * y + c * x * y));
    vec3 col = k * vec3(1.0) + (1.0 - k) * vec3(0.0, 0.0, 1.0);
    return col * LN + step(0.0, LN) * spec;
}

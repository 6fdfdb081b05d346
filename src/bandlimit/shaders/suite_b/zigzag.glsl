// zigzag — Yang & Barnes 2018 §4 (RGB): stripes along s = x + 0.8 sin(y), thresholded by
// sign(sin s), over a blue-white gradient in cos(s/2), plus a specular lobe (exponent 50) from the
// unclamped L.N, and 0.1 ambient.
vec3 shade(vec2 p) {
    vec2 X = p * 20.0;
    vec3 L = normalize(vec3(0.3, 0.8, 1.0));
    float LN = L.z;
    vec3 R = 2.0 * LN * vec3(0.0, 0.0, 1.0) - L;
    vec3 V = normalize(vec3(-X, 50.0));
    float s = X.x + 0.8 * sin(X.y);
    float m = 0.5 + 0.5 * sign(0.5 * sin(s));
    vec3 c1 = vec3(1.0);
    vec3 c2 = vec3(0.3, 0.3, 1.0);
    vec3 base = c1 + (c2 - c1) * (0.5 + 0.5 * cos(s / 2.0));
    return 0.8 * LN * m * base + pow(max(dot(R, V), 0.0), 50.0) + 0.1;
}

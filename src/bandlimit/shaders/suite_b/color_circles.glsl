// color_circles — Yang & Barnes 2018 §4 (RGB): the circles grid with a radius that varies per
// cell, r = r0 (0.8 + 0.1 sin(i + j) + 0.1 cos(i - j)) over the cell index (i, j) = x/d −
// fract(x/d), coloured by slow sines of the position, plus a gated specular lobe (exponent 25).
vec3 shade(vec2 p) {
    vec2 X = p * 20.0;
    vec3 L = normalize(vec3(0.3, 0.8, 1.0));
    float LN = L.z;
    vec3 R = 2.0 * LN * vec3(0.0, 0.0, 1.0) - L;
    vec3 V = normalize(vec3(-X, 50.0));
    float spec = pow(max(dot(R, V), 0.0), 25.0);
    float r0 = 25.0 / 3.0;
    float gap = 5.0 / 3.0;
    float d = 2.0 * r0 + 2.0 * gap;
    float i = X.x / d - fract(X.x / d);
    float j = X.y / d - fract(X.y / d);
    float r = r0 * (0.8 + 0.1 * sin(i + j) + 0.1 * cos(i - j));
    float u = fract(X.x / d) * d - gap;
    float w = fract(X.y / d) * d - gap;
    float rho = sqrt((u - r0) * (u - r0) + (w - r0) * (w - r0));
    float inside = 0.5 - 0.5 * sign(rho - r);
    vec3 col = vec3(0.6 + 0.4 * sin(X.x / 10.0), 0.0, 0.5 + 0.5 * cos(X.y / 10.0));
    return col * LN * inside + step(0.0, LN) * spec;
}

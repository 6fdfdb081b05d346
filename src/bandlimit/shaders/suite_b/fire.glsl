// fire — Yang & Barnes 2018 §4 (RGB), their largest: a six-colour fire palette looked up twice
// along wavy bands s1 = 2 sin(0.005 x²) + y and s2 = s1 + 1.5 (t = 0), each lookup five nested
// selects on q = mod(s, 6) between lerps by 1 − fract(s), the two picked by a zigzag mask.
vec3 lerp(vec3 a, vec3 b, float t) {
    return a * t + b * (1.0 - t);
}

vec3 palette(float s) {
    vec3 P[6] = vec3[6](vec3(0.0), vec3(1.0, 0.0, 0.0), vec3(1.0, 0.27, 0.0),
                        vec3(1.0, 0.65, 0.0), vec3(1.0, 1.0, 0.0), vec3(1.0));
    float q = mod(s, 6.0);
    float phi = 1.0 - fract(s);
    vec3 col = lerp(P[0], P[1], phi);
    for (int k = 1; k <= 5; k++) {
        if (q >= float(k)) {
            col = lerp(P[k], P[(k + 1) % 6], phi);
        }
    }
    return col;
}

vec3 shade(vec2 p) {
    vec2 X = p * 20.0;
    vec3 L = normalize(vec3(0.3, 0.8, 1.0));
    float LN = L.z;
    vec3 R = 2.0 * LN * vec3(0.0, 0.0, 1.0) - L;
    vec3 V = normalize(vec3(-X, 50.0));
    float spec = pow(max(dot(R, V), 0.0), 25.0);
    float x = X.x;
    float y = X.y + 55.0;
    float m = 0.5 + 0.5 * sign(0.5 * sin(x + 0.8 * sin(y)));
    float s1 = 2.0 * sin(0.005 * x * x) + y;
    float s2 = s1 + 1.5;
    vec3 col = m >= 1.0 ? palette(s1) : palette(s2);
    return col * LN + step(0.0, LN) * spec;
}

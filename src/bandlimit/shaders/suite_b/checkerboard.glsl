// checkerboard — Yang & Barnes 2018 §4 (grey): a checkerboard of 20-unit squares from two
// thresholded fracts, lit by the constant diffuse term of their plane (LN = L.N, L =
// normalize(0.3, 0.8, 1), N = +z) plus an ungated specular lobe (exponent 50) for a viewer above
// the origin at height 50. World units are 20 per unit of p, so one square is half a unit.
vec3 shade(vec2 p) {
    vec2 X = p * 20.0;
    vec3 L = normalize(vec3(0.3, 0.8, 1.0));
    float LN = L.z;
    vec3 R = 2.0 * LN * vec3(0.0, 0.0, 1.0) - L;
    vec3 V = normalize(vec3(-X, 50.0));
    float spec = pow(max(dot(R, V), 0.0), 50.0);
    float ss = step(0.5, fract(X.x / 20.0));
    float tt = step(0.5, fract(X.y / 20.0));
    float c = ss * tt + (1.0 - ss) * (1.0 - tt);
    return vec3(LN * c + spec);
}

// circles — Yang & Barnes 2018 §4 (grey): a grid of discs of radius 25/3 in 20-unit cells with a
// 5/3 gap, u = fract(x/d)·d − gap, inside = 1/2 − sign(rho − r0)/2, times the diffuse term.
vec3 shade(vec2 p) {
    vec2 X = p * 20.0;
    float LN = normalize(vec3(0.3, 0.8, 1.0)).z;
    float r0 = 25.0 / 3.0;
    float gap = 5.0 / 3.0;
    float d = 2.0 * r0 + 2.0 * gap;
    float u = fract(X.x / d) * d - gap;
    float w = fract(X.y / d) * d - gap;
    float rho = sqrt((u - r0) * (u - r0) + (w - r0) * (w - r0));
    float inside = 0.5 - 0.5 * sign(rho - r0);
    return vec3(LN * inside);
}

// early_return: functions with several early returns inside branches, including one in the
// entry point itself.
vec3 band(float t) {
    if (t < 0.25) {
        return vec3(1.0, 0.2, 0.2);
    } else if (t < 0.5) {
        return vec3(0.2, 1.0, 0.2);
    }
    if (t < 0.75) return vec3(0.2, 0.2, 1.0);
    return vec3(1.0);
}

vec3 shade(vec2 p) {
    vec2 c = fract(p * 0.5) - 0.5;
    float d = length(c);
    if (d > 0.45) {
        return vec3(0.05);
    }
    return band(fract(d * 4.0 + p.x * 0.1));
}

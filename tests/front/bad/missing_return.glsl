float ramp(float x) {
    float y = x * 2.0;
}

vec3 shade(vec2 p) {
    return vec3(ramp(p.x));
}

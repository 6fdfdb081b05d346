const float SCALE = 2.0;

vec3 shade(vec2 p) {
    SCALE = 3.0;
    return vec3(p * SCALE, 0.0);
}

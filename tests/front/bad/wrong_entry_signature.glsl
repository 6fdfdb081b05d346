vec3 shade(float x) {
    return vec3(fract(x));
}

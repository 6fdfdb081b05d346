uniform Params {
    float scale;
};

vec3 shade(vec2 p) {
    return vec3(fract(p.x * scale));
}

float detail(vec2 p);

vec3 shade(vec2 p) {
    return vec3(detail(p));
}

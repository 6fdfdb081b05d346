vec3 shade(vec2 p);
#version 330
vec3 shade(vec2 p) {
    return vec3(p.x);
}

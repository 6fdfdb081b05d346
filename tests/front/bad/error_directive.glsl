#ifndef QUALITY
#error define QUALITY before including this shader
#endif
vec3 shade(vec2 p) {
    return vec3(p.x);
}

#include "common.glsl"

vec3 shade(vec2 p) {
    return vec3(p.x);
}

uniform samplerCube sky;

vec3 shade(vec2 p) {
    return texture(sky, vec3(p, 1.0)).rgb;
}

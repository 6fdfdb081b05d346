struct Light { vec3 color; float power; };
uniform Light light;

vec3 shade(vec2 p) {
    return light.color * light.power;
}

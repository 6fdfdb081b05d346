uniform sampler2D layers[2];

vec3 shade(vec2 p) {
    return texture(layers[0], p).rgb;
}

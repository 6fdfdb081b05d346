// palette_cosine: the cosine palette a + b cos(6.28318 (c t + d)) over concentric bands.
// entry: Shadertoy mainImage
// licence: MIT (bandlimit authors)
vec3 palette(in float t, in vec3 a, in vec3 b, in vec3 c, in vec3 d) {
    return a + b * cos(6.28318 * (c * t + d));
}

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 uv = (fragCoord * 2.0 - iResolution.xy) / iResolution.y;
    float t = fract(length(uv) * 3.0);
    vec3 col = palette(t, vec3(0.5), vec3(0.5), vec3(1.0), vec3(0.0, 0.33, 0.67));
    fragColor = vec4(col, 1.0);
}

// shadertoy_tiles: mainImage with user-renamed parameters, aspect-correct uv from
// iResolution.y, an early `return` after writing the colour, and iMouse.
void mainImage(out vec4 color, in vec2 coord) {
    vec2 uv = (2.0 * coord - iResolution.xy) / iResolution.y;
    vec2 g = fract(uv * 4.0) - 0.5;
    float d = max(abs(g.x), abs(g.y));
    color = vec4(vec3(0.1, 0.1, 0.15), 1.0);
    if (d > 0.42) {
        color = vec4(0.9, 0.9, 0.8, 1.0);
        return;
    }
    float m = iMouse.x / iResolution.x;
    color.rgb += vec3(0.6 * m, 0.3, 0.5) * smoothstep(0.4, 0.1, d);
}

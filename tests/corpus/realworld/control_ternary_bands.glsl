// control_ternary_bands: nested ?: on varying values choose one of three colours per band.
// entry: Shadertoy mainImage
// licence: MIT (bandlimit authors)
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 uv = fragCoord / iResolution.y * 5.0;
    float t = fract(uv.x + 0.3 * sin(uv.y * 2.0));
    vec3 col = t < 0.3 ? vec3(0.9, 0.2, 0.1) : (t < 0.6 ? vec3(0.1, 0.6, 0.3) : vec3(0.1, 0.2, 0.7));
    col *= fract(uv.y) > 0.5 ? 1.0 : 0.7;
    fragColor = vec4(col, 1.0);
}

// grid_smoothstep_lines: thin grid lines from the distance to the nearest cell edge, smoothstep.
// entry: Shadertoy mainImage
// licence: MIT (bandlimit authors)
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 uv = fragCoord / iResolution.y * 10.0;
    vec2 f = fract(uv);
    vec2 e = min(f, 1.0 - f);
    float d = min(e.x, e.y);
    float line = 1.0 - smoothstep(0.02, 0.05, d);
    fragColor = vec4(vec3(0.02, 0.05, 0.1) + line * vec3(0.1, 0.9, 0.6), 1.0);
}

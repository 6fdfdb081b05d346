// shadertoy_grid_glow: a neon grid: 1 / distance to the nearest line, clamped, plus a vignette.
// entry: Shadertoy mainImage
// licence: MIT (bandlimit authors)
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 uv = (fragCoord - 0.5 * iResolution.xy) / iResolution.y;
    vec2 g = abs(fract(uv * 8.0) - 0.5);
    float d = min(g.x, g.y);
    float glow = clamp(0.02 / max(d, 0.001), 0.0, 1.0);
    vec3 col = vec3(0.9, 0.2, 0.8) * glow;
    col *= 1.0 - 0.5 * dot(uv, uv);
    fragColor = vec4(col, 1.0);
}

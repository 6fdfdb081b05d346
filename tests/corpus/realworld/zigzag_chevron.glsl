// zigzag_chevron: chevrons: stripes of fract(y + abs(fract(x) - 0.5)) with a two-colour mix.
// entry: Shadertoy mainImage
// licence: MIT (bandlimit authors)
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 uv = fragCoord / iResolution.y * 6.0;
    float v = fract(uv.y + abs(fract(uv.x) - 0.5));
    float s = smoothstep(0.48, 0.52, v);
    vec3 col = mix(vec3(0.1, 0.3, 0.6), vec3(0.95, 0.85, 0.2), s);
    fragColor = vec4(col, 1.0);
}

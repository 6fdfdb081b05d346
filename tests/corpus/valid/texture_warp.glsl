// texture_warp: Shadertoy mainImage sampling iChannel0 with texture() at a sine-warped
// coordinate, plus a second tap with an explicit LOD (textureLod).
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 uv = fragCoord / iResolution.xy;
    vec2 warp = uv + 0.03 * vec2(sin(uv.y * 12.0 + iTime), cos(uv.x * 9.0));
    vec4 a = texture(iChannel0, warp * 2.0);
    vec4 b = textureLod(iChannel0, uv.yx, 0.0);
    fragColor = vec4(mix(a.rgb, b.gbr, 0.3), 1.0);
}

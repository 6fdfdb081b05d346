// stripes_diagonal_mod: diagonal stripes as mod(x + y, 2.0) < 1.0 with a ternary colour pick.
// entry: Shadertoy mainImage
// licence: MIT (bandlimit authors)
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 uv = fragCoord / iResolution.y * 12.0;
    vec3 col = mod(uv.x + uv.y, 2.0) < 1.0 ? vec3(0.95, 0.3, 0.2) : vec3(0.98, 0.95, 0.9);
    fragColor = vec4(col, 1.0);
}

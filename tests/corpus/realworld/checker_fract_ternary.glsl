// checker_fract_ternary: a checkerboard from two half-period tests, fract(x) > 0.5 ? a : b,
// combined with != (an exclusive or).
// entry: Shadertoy mainImage
// licence: MIT (bandlimit authors)
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 uv = fragCoord / iResolution.y * 4.0;
    bool a = fract(uv.x) > 0.5;
    bool b = fract(uv.y) > 0.5;
    vec3 col = (a != b) ? vec3(0.9, 0.85, 0.7) : vec3(0.2, 0.15, 0.1);
    fragColor = vec4(col, 1.0);
}

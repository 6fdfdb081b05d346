// grid_major_minor: graph paper: minor lines every cell, major lines every fifth, mod() on floor.
// entry: Shadertoy mainImage
// licence: MIT (bandlimit authors)
float lines(vec2 uv, float w) {
    vec2 g = abs(fract(uv - 0.5) - 0.5);
    return 1.0 - smoothstep(w, w + 0.02, min(g.x, g.y));
}

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 uv = fragCoord / iResolution.y * 20.0;
    float minor = lines(uv, 0.03);
    float major = lines(uv / 5.0, 0.01);
    vec3 col = vec3(0.97, 0.97, 0.92);
    col = mix(col, vec3(0.6, 0.75, 0.9), minor);
    col = mix(col, vec3(0.2, 0.4, 0.8), major);
    fragColor = vec4(col, 1.0);
}

// tiling_rotated_cells: each cell rotated by a different angle chosen from its index (mat2).
// entry: Shadertoy mainImage
// licence: MIT (bandlimit authors)
mat2 rot(float a) {
    float c = cos(a), s = sin(a);
    return mat2(c, s, -s, c);
}

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 uv = fragCoord / iResolution.y * 5.0;
    vec2 id = floor(uv);
    vec2 q = fract(uv) - 0.5;
    q = rot((id.x + id.y * 3.0) * 0.4) * q;
    vec2 b = abs(q) - vec2(0.3, 0.08);
    float d = max(b.x, b.y);
    vec3 col = mix(vec3(0.9, 0.5, 0.1), vec3(0.1), smoothstep(0.0, 0.01, d));
    fragColor = vec4(col, 1.0);
}

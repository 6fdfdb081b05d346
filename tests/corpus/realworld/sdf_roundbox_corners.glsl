// sdf_roundbox_corners: a rounded box (box distance minus a radius) on a tiled grid.
// entry: Shadertoy mainImage
// licence: MIT (bandlimit authors)
float sdRoundBox(vec2 p, vec2 b, float r) {
    vec2 q = abs(p) - b + r;
    return min(max(q.x, q.y), 0.0) + length(max(q, 0.0)) - r;
}

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 uv = fragCoord / iResolution.y * 3.0;
    vec2 id = floor(uv);
    vec2 q = fract(uv) - 0.5;
    float d = sdRoundBox(q, vec2(0.4, 0.3), 0.12);
    float inside = smoothstep(0.01, 0.0, d);
    vec3 tint = 0.5 + 0.5 * cos(vec3(0.0, 2.0, 4.0) + id.x + 2.0 * id.y);
    fragColor = vec4(mix(vec3(0.05), tint, inside), 1.0);
}

// hex_tiles_cell_id: hexagonal tiles coloured per cell: the cell id is uv - local, hashed.
// entry: Shadertoy mainImage
// licence: MIT (bandlimit authors)
vec4 hexCoords(vec2 uv) {
    vec2 r = vec2(1.0, 1.73205);
    vec2 h = r * 0.5;
    vec2 a = mod(uv, r) - h;
    vec2 b = mod(uv - h, r) - h;
    vec2 gv = length(a) < length(b) ? a : b;
    return vec4(gv, uv - gv);
}

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 uv = fragCoord / iResolution.y * 6.0;
    vec4 hc = hexCoords(uv);
    float n = fract(sin(dot(hc.zw, vec2(12.9898, 78.233))) * 43758.5453);
    vec2 q = abs(hc.xy);
    float d = max(dot(q, normalize(vec2(1.0, 1.73205))), q.x);
    vec3 col = (0.5 + 0.5 * cos(6.28318 * (n + vec3(0.0, 0.33, 0.67)))) * step(d, 0.45);
    fragColor = vec4(col, 1.0);
}

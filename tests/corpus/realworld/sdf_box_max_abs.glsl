// sdf_box_max_abs: the exact box distance, length(max(d, 0)) + min(max(d.x, d.y), 0).
// entry: Shadertoy mainImage
// licence: MIT (bandlimit authors)
float sdBox(in vec2 p, in vec2 b) {
    vec2 d = abs(p) - b;
    return length(max(d, 0.0)) + min(max(d.x, d.y), 0.0);
}

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 uv = (2.0 * fragCoord - iResolution.xy) / iResolution.y;
    vec2 cell = fract(uv * 2.0) - 0.5;
    float d = sdBox(cell, vec2(0.3, 0.18));
    vec3 col = (d > 0.0) ? vec3(0.9, 0.6, 0.3) : vec3(0.65, 0.85, 1.0);
    col *= 1.0 - exp(-6.0 * abs(d));
    col *= 0.8 + 0.2 * cos(150.0 * d);
    fragColor = vec4(col, 1.0);
}

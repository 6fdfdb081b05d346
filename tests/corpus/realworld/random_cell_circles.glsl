// random_cell_circles: a circle per cell with a random radius and offset from a vec2 hash.
// entry: Shadertoy mainImage
// licence: MIT (bandlimit authors)
vec2 hash22(vec2 p) {
    p = vec2(dot(p, vec2(127.1, 311.7)), dot(p, vec2(269.5, 183.3)));
    return fract(sin(p) * 43758.5453);
}

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 uv = fragCoord / iResolution.y * 8.0;
    vec2 id = floor(uv);
    vec2 f = fract(uv);
    vec2 h = hash22(id);
    vec2 c = 0.3 + 0.4 * h;
    float r = 0.1 + 0.15 * h.x;
    float d = length(f - c) - r;
    vec3 col = vec3(0.08) + vec3(0.9, 0.7 * h.y, 0.3) * smoothstep(0.01, 0.0, d);
    fragColor = vec4(col, 1.0);
}

// brick_mortar_smoothstep: bricks with soft mortar edges and a random shade per brick.
// entry: Shadertoy mainImage
// licence: MIT (bandlimit authors)
float hash(vec2 p) {
    return fract(sin(dot(p, vec2(12.9898, 78.233))) * 43758.5453);
}

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 uv = fragCoord / iResolution.y * vec2(4.0, 8.0);
    float row = floor(uv.y);
    uv.x += mod(row, 2.0) * 0.5;
    vec2 id = floor(uv);
    vec2 f = fract(uv);
    vec2 e = smoothstep(0.0, 0.06, f) * smoothstep(1.0, 0.94, f);
    float brick = e.x * e.y;
    vec3 tone = vec3(0.55, 0.2, 0.12) * (0.75 + 0.5 * hash(id));
    fragColor = vec4(mix(vec3(0.75, 0.72, 0.68), tone, brick), 1.0);
}

// truchet_arcs: quarter-circle Truchet tiles, the tile flipped by a sin-dot hash of the cell.
// entry: Shadertoy mainImage
// licence: MIT (bandlimit authors)
float hash21(vec2 p) {
    return fract(sin(dot(p, vec2(12.9898, 78.233))) * 43758.5453);
}

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 uv = fragCoord / iResolution.y * 6.0;
    vec2 id = floor(uv);
    vec2 g = fract(uv) - 0.5;
    if (hash21(id) < 0.5) g.x = -g.x;
    vec2 c = g.x > -g.y ? vec2(0.5) : vec2(-0.5);
    float d = abs(length(g - c) - 0.5);
    float w = smoothstep(0.11, 0.09, d);
    fragColor = vec4(mix(vec3(0.1, 0.12, 0.2), vec3(0.95, 0.8, 0.5), w), 1.0);
}

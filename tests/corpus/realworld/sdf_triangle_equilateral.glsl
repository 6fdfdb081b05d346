// sdf_triangle_equilateral: the equilateral triangle distance with a mirror (abs) and a clamp.
// entry: Shadertoy mainImage
// licence: MIT (bandlimit authors)
float sdTriangle(in vec2 p, in float r) {
    const float k = 1.7320508;
    p.x = abs(p.x) - r;
    p.y = p.y + r / k;
    if (p.x + k * p.y > 0.0) {
        p = vec2(p.x - k * p.y, -k * p.x - p.y) / 2.0;
    }
    p.x -= clamp(p.x, -2.0 * r, 0.0);
    return -length(p) * sign(p.y);
}

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 uv = (fragCoord - 0.5 * iResolution.xy) / iResolution.y * 5.0;
    vec2 q = fract(uv) - 0.5;
    float d = sdTriangle(q, 0.3);
    vec3 col = mix(vec3(0.95, 0.9, 0.8), vec3(0.2, 0.3, 0.6), smoothstep(0.02, 0.0, d));
    fragColor = vec4(col, 1.0);
}

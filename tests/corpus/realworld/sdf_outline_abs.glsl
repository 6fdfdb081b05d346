// sdf_outline_abs: outlines of a circle and a box from abs(d) - width, drawn with smoothstep.
// entry: Shadertoy mainImage
// licence: MIT (bandlimit authors)
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 uv = fragCoord / iResolution.xy * 4.0;
    vec2 q = fract(uv) - 0.5;
    float circle = length(q) - 0.3;
    vec2 e = abs(q) - vec2(0.22);
    float box = length(max(e, 0.0)) + min(max(e.x, e.y), 0.0);
    float line1 = abs(circle) - 0.02;
    float line2 = abs(box) - 0.015;
    vec3 col = vec3(1.0);
    col = mix(col, vec3(0.1, 0.2, 0.8), 1.0 - smoothstep(0.0, 0.01, line1));
    col = mix(col, vec3(0.8, 0.2, 0.1), 1.0 - smoothstep(0.0, 0.01, line2));
    fragColor = vec4(col, 1.0);
}

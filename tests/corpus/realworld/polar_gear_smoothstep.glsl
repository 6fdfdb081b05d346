// polar_gear_smoothstep: a gear outline: clamp(cos(a * teeth)) modulating the radius, a hole.
// entry: Shadertoy mainImage
// licence: MIT (bandlimit authors)
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 uv = fragCoord / iResolution.y * 2.0;
    vec2 q = fract(uv) - 0.5;
    float r = length(q) * 2.0;
    float a = atan(q.y, q.x);
    float f = smoothstep(-0.5, 1.0, cos(a * 10.0)) * 0.2 + 0.5;
    float gear = 1.0 - smoothstep(f, f + 0.02, r);
    float hole = smoothstep(0.18, 0.2, r);
    vec3 col = vec3(0.6, 0.62, 0.65) * gear * hole;
    fragColor = vec4(col, 1.0);
}

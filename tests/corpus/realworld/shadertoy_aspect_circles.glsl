// shadertoy_aspect_circles: the usual Shadertoy set-up: uv = fragCoord / iResolution.xy,
// uv -= 0.5, uv.x *= aspect; concentric circles by mod(length, 0.1) < 0.05.
// entry: Shadertoy mainImage
// licence: MIT (bandlimit authors)
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 uv = fragCoord.xy / iResolution.xy;
    uv -= 0.5;
    uv.x *= iResolution.x / iResolution.y;
    float d = length(uv);
    float c = mod(d, 0.1) < 0.05 ? 1.0 : 0.0;
    fragColor = vec4(vec3(c), 1.0);
}

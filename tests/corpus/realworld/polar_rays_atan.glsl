// polar_rays_atan: sun rays, step() of sin(angle * n) around the screen centre.
// entry: Shadertoy mainImage
// licence: MIT (bandlimit authors)
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 uv = (fragCoord - 0.5 * iResolution.xy) / iResolution.y;
    float a = atan(uv.y, uv.x);
    float rays = step(0.0, sin(a * 24.0 + iTime));
    float r = length(uv);
    vec3 col = mix(vec3(1.0, 0.85, 0.2), vec3(1.0, 0.5, 0.1), rays);
    col = r < 0.12 ? vec3(1.0, 1.0, 0.7) : col;
    fragColor = vec4(col, 1.0);
}

// polar_kaleidoscope: angle folded into a sector with mod() and abs(), back to Cartesian, a grid.
// entry: Shadertoy mainImage
// licence: MIT (bandlimit authors)
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 uv = (fragCoord - 0.5 * iResolution.xy) / iResolution.y * 4.0;
    float a = atan(uv.y, uv.x);
    float r = length(uv);
    float sector = 6.2831853 / 8.0;
    a = mod(a, sector);
    a = abs(a - 0.5 * sector);
    vec2 k = vec2(cos(a), sin(a)) * r;
    vec2 g = abs(fract(k * 2.0) - 0.5);
    float line = smoothstep(0.05, 0.1, min(g.x, g.y));
    fragColor = vec4(mix(vec3(0.9, 0.3, 0.5), vec3(0.1, 0.1, 0.2), line), 1.0);
}

// voronoi_manhattan: cellular noise with the Manhattan metric |dx| + |dy| (diamond cells).
// entry: Shadertoy mainImage
// licence: MIT (bandlimit authors)
vec2 rnd2(vec2 p) {
    return fract(sin(vec2(dot(p, vec2(12.9898, 78.233)), dot(p, vec2(39.346, 11.135)))) * 43758.5453);
}

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 uv = fragCoord / iResolution.y * 5.0;
    vec2 i = floor(uv);
    vec2 f = fract(uv);
    float md = 10.0;
    for (int y = -1; y <= 1; y++) {
        for (int x = -1; x <= 1; x++) {
            vec2 o = vec2(x, y);
            vec2 d = abs(o + rnd2(i + o) - f);
            md = min(md, d.x + d.y);
        }
    }
    vec3 col = vec3(1.0 - md) * vec3(0.9, 0.6, 1.0);
    col *= 0.5 + 0.5 * step(0.5, fract(md * 6.0));
    fragColor = vec4(col, 1.0);
}

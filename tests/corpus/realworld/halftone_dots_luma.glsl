// halftone_dots_luma: halftone: a dot per cell whose radius follows a smooth gradient's brightness.
// entry: Shadertoy mainImage
// licence: MIT (bandlimit authors)
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 uv = fragCoord / iResolution.xy;
    float cells = 40.0;
    vec2 g = uv * cells;
    vec2 centre = (floor(g) + 0.5) / cells;
    float luma = 0.5 + 0.5 * sin(centre.x * 6.0) * cos(centre.y * 4.0);
    float r = 0.5 * sqrt(luma);
    float d = length(fract(g) - 0.5);
    float ink = 1.0 - smoothstep(r - 0.05, r, d);
    fragColor = vec4(vec3(1.0 - ink), 1.0);
}

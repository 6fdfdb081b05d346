// three_circles.glsl in shade(vec2 p) form.
uniform float radius;

vec3 shade(vec2 p) {
    vec2 cell = fract(p * 6.0) - 0.5;
    float r = radius > 0.0 ? radius : 0.3;
    float inside = 1.0 - step(r, length(cell));
    return mix(vec3(0.95), vec3(0.8, 0.2, 0.1), inside);
}

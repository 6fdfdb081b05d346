#version 300 es
// es300_shade: a GLSL ES 3.00 file (#version 300 es, default precision) with a shade entry:
// concentric squares with int/float mixing made explicit.
precision highp float;
precision highp int;

vec3 shade(vec2 p) {
    vec2 c = abs(p - vec2(4.0));
    float d = max(c.x, c.y);
    int ring = int(floor(d * 2.0));
    float odd = float(ring - 2 * (ring / 2));
    return mix(vec3(0.1, 0.2, 0.3), vec3(0.9, 0.8, 0.6), odd);
}

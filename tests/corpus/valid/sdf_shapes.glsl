// sdf_shapes: 2D signed distance functions (box, circle, segment), a polynomial smooth
// union with clamp/mix, and banded distance shading.
float sdBox(vec2 q, vec2 b) {
    vec2 d = abs(q) - b;
    return length(max(d, 0.0)) + min(max(d.x, d.y), 0.0);
}

float sdCircle(vec2 q, float r) {
    return length(q) - r;
}

float sdSegment(vec2 q, vec2 a, vec2 b) {
    vec2 pa = q - a;
    vec2 ba = b - a;
    float h = clamp(dot(pa, ba) / dot(ba, ba), 0.0, 1.0);
    return length(pa - ba * h);
}

float smin(float a, float b, float k) {
    float h = clamp(0.5 + 0.5 * (b - a) / k, 0.0, 1.0);
    return mix(b, a, h) - k * h * (1.0 - h);
}

vec3 shade(vec2 p) {
    vec2 q = p - vec2(4.0);
    float d = smin(sdBox(q - vec2(-1.0, 0.5), vec2(1.2, 0.8)), sdCircle(q - vec2(1.2, -0.6), 1.1), 0.5);
    d = min(d, sdSegment(q, vec2(-3.0, -3.0), vec2(3.0, -2.0)) - 0.15);
    vec3 col = d > 0.0 ? vec3(0.9, 0.6, 0.3) : vec3(0.65, 0.85, 1.0);
    col *= 1.0 - exp(-3.0 * abs(d));
    col *= 0.8 + 0.2 * cos(40.0 * d);
    return col;
}

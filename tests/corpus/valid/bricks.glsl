// bricks: running-bond brick wall; user function with `in` parameters, mod() row offset,
// mortar lines from step(), mix between two brick tones.
const vec2 BRICK = vec2(1.0, 0.45);
const float MORTAR = 0.06;

float mortar(in vec2 local, in vec2 size) {
    vec2 m = step(vec2(MORTAR), local) * step(local, size - MORTAR);
    return m.x * m.y;
}

vec3 shade(vec2 p) {
    vec2 q = p / BRICK;
    float row = floor(q.y);
    q.x += mod(row, 2.0) * 0.5;
    vec2 local = fract(q) * BRICK;
    float tone = fract(sin(floor(q.x) * 7.31 + row * 3.17) * 0.5 + 0.5);
    vec3 brick = mix(vec3(0.55, 0.2, 0.12), vec3(0.7, 0.3, 0.18), tone);
    return mix(vec3(0.8, 0.78, 0.72), brick, mortar(local, BRICK));
}

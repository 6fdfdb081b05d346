// control_out_params: a helper returning two values through out parameters (cell id and local
// coordinate) and one updating a colour through inout.
// entry: vec3 shade(vec2 p)
// licence: MIT (bandlimit authors)
void cellOf(in vec2 p, in float scale, out vec2 id, out vec2 local) {
    vec2 q = p * scale;
    id = floor(q);
    local = fract(q) - 0.5;
}

void addRing(inout vec3 col, in vec2 q, in float r, in vec3 tint) {
    float d = abs(length(q) - r);
    col = mix(col, tint, 1.0 - smoothstep(0.03, 0.05, d));
}

vec3 shade(vec2 p) {
    vec2 id, q;
    cellOf(p, 1.5, id, q);
    vec3 col = vec3(0.08);
    float parity = mod(id.x + id.y, 2.0);
    addRing(col, q, 0.35, vec3(0.9, 0.6, 0.2));
    addRing(col, q, 0.2, parity > 0.5 ? vec3(0.2, 0.8, 0.9) : vec3(0.9, 0.2, 0.5));
    return col;
}

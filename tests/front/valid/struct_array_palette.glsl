// struct_array_palette: a const array of structs read at a computed index, struct out params
struct Stop { float at; vec3 color; };
const Stop STOPS[3] = Stop[3](Stop(0.0, vec3(0.1, 0.1, 0.4)), Stop(0.5, vec3(0.9, 0.5, 0.1)),
                              Stop(1.0, vec3(1.0, 1.0, 0.9)));

void pick(float t, out Stop lo, out Stop hi) {
    int k = t < STOPS[1].at ? 0 : 1;
    lo = STOPS[k];
    hi = STOPS[k + 1];
}

vec3 shade(vec2 p) {
    float t = fract(p.x * 0.5 + p.y * 0.25);
    Stop lo, hi;
    pick(t, lo, hi);
    return mix(lo.color, hi.color, (t - lo.at) / (hi.at - lo.at));
}

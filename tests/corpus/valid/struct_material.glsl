// struct_material: a struct type, a function returning a struct, struct constructors,
// field reads and a field assignment.
struct Material {
    vec3 albedo;
    float gloss;
};

Material pick(vec2 p) {
    float band = step(0.5, fract(p.y * 0.5));
    Material a = Material(vec3(0.8, 0.2, 0.2), 0.3);
    Material b = Material(vec3(0.2, 0.3, 0.8), 0.9);
    Material m = band > 0.5 ? a : b;
    m.gloss *= 0.5 + 0.5 * fract(p.x);
    return m;
}

vec3 shade(vec2 p) {
    Material m = pick(p);
    return m.albedo * (0.4 + 0.6 * m.gloss);
}

// sdf_fwidth_aa: a disc antialiased by hand with fwidth(d) (the author's own AA attempt).
// entry: vec3 shade(vec2 p)
// licence: MIT (bandlimit authors)
vec3 shade(vec2 p) {
    vec2 q = fract(p) - 0.5;
    float d = length(q) - 0.35;
    float w = fwidth(d);
    float a = smoothstep(w, -w, d);
    return mix(vec3(0.9), vec3(0.1, 0.4, 0.7), a);
}

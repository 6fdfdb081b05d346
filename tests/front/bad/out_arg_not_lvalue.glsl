void split(float x, out float whole, out float part) {
    whole = floor(x);
    part = x - whole;
}

vec3 shade(vec2 p) {
    float w;
    split(p.x, w, 0.5);
    return vec3(w);
}

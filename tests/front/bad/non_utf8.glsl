// café au lait
vec3 shade(vec2 p) { return vec3(0.0); }

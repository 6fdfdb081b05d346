// Solid stripes: thin dark bands along a tilted axis, from step of fract.
vec3 shade(vec3 p) {
    float s = dot(p, vec3(0.6, 0.3, 0.74)) * 30.0;
    float line = step(0.8, fract(s));
    return mix(vec3(0.9, 0.85, 0.7), vec3(0.2, 0.15, 0.1), line);
}

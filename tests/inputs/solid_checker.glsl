// A 3D checkerboard (solid): cubes of side 1/16 alternate colour.
vec3 shade(vec3 p) {
    vec3 c = floor(p * 16.0);
    float k = mod(c.x + c.y + c.z, 2.0);
    return vec3(k);
}

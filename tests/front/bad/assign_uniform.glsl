uniform float u_time;

vec3 shade(vec2 p) {
    u_time += 1.0;
    return vec3(fract(p.x + u_time));
}

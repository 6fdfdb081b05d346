// random_maze_threshold: a maze of walls: per cell a hash picks a horizontal or a vertical bar.
// entry: plain main() with u_resolution, gl_FragCoord, gl_FragColor
// licence: MIT (bandlimit authors)
#ifdef GL_ES
precision mediump float;
#endif

uniform vec2 u_resolution;

float rnd(vec2 c) {
    return fract(sin(dot(c, vec2(12.9898, 78.233))) * 43758.5453);
}

void main() {
    vec2 st = gl_FragCoord.xy / u_resolution.xy * 12.0;
    vec2 cell = floor(st);
    vec2 f = fract(st);
    float wall = rnd(cell) > 0.5 ? step(0.85, f.x) : step(0.85, f.y);
    gl_FragColor = vec4(mix(vec3(0.9, 0.9, 0.85), vec3(0.1, 0.15, 0.3), wall), 1.0);
}

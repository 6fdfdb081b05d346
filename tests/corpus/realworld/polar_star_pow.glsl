// polar_star_pow: a five-pointed star from the polar form r < a + b * pow(|cos|, k).
// entry: plain main() with u_resolution, gl_FragCoord, gl_FragColor
// licence: MIT (bandlimit authors)
#ifdef GL_ES
precision mediump float;
#endif

uniform vec2 u_resolution;

void main() {
    vec2 st = gl_FragCoord.xy / u_resolution.xy * 3.0;
    vec2 pos = fract(st) - 0.5;
    float r = length(pos);
    float a = atan(pos.y, pos.x) + 1.5708;
    float shape = 0.18 + 0.2 * pow(abs(cos(a * 2.5)), 6.0);
    float star = 1.0 - smoothstep(shape - 0.01, shape, r);
    gl_FragColor = vec4(mix(vec3(0.1, 0.1, 0.3), vec3(1.0, 0.9, 0.3), star), 1.0);
}

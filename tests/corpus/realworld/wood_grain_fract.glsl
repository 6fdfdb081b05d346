// wood_grain_fract: planks: floor() per plank with a random offset, grain lines from a warped fract.
// entry: plain main() with u_resolution, gl_FragCoord, gl_FragColor
// licence: MIT (bandlimit authors)
#ifdef GL_ES
precision mediump float;
#endif

uniform vec2 u_resolution;

float rand(float n) {
    return fract(sin(n * 91.3458) * 47453.5453);
}

void main() {
    vec2 st = gl_FragCoord.xy / u_resolution.xy * vec2(6.0, 1.5);
    float plank = floor(st.x);
    float y = st.y + rand(plank) * 3.0;
    float grain = fract((y + 0.15 * sin(y * 3.0 + plank)) * 7.0);
    float line = smoothstep(0.7, 0.9, grain);
    float gap = step(0.97, fract(st.x));
    vec3 color = mix(vec3(0.75, 0.5, 0.3), vec3(0.5, 0.3, 0.15), line);
    color = mix(color, vec3(0.1, 0.05, 0.02), gap);
    gl_FragColor = vec4(color, 1.0);
}

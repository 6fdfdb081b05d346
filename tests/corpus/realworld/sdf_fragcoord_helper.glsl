// sdf_fragcoord_helper: a helper function that reads gl_FragCoord itself (no parameter), a
// capsule (segment) distance with clamp(dot / dot), Book of Shaders style.
// entry: plain main() with u_resolution, gl_FragCoord, gl_FragColor
// licence: MIT (bandlimit authors)
#ifdef GL_ES
precision mediump float;
#endif

uniform vec2 u_resolution;

vec2 screenUV() {
    return gl_FragCoord.xy / u_resolution.xy;
}

float sdSegment(vec2 p, vec2 a, vec2 b) {
    vec2 pa = p - a, ba = b - a;
    float h = clamp(dot(pa, ba) / dot(ba, ba), 0.0, 1.0);
    return length(pa - ba * h);
}

void main() {
    vec2 st = fract(screenUV() * 3.0);
    float d = sdSegment(st, vec2(0.2, 0.3), vec2(0.8, 0.7)) - 0.08;
    vec3 color = mix(vec3(1.0, 0.5, 0.2), vec3(0.1), smoothstep(0.0, 0.01, d));
    gl_FragColor = vec4(color, 1.0);
}

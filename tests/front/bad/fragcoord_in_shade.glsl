vec3 shade(vec2 p) {
    vec2 q = gl_FragCoord.xy / 256.0;
    return vec3(q, p.x);
}

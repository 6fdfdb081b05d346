// shadertoy_main_wrapper: a Shadertoy port for glslCanvas: mainImage plus a main() that calls it
// with gl_FragColor and gl_FragCoord.xy, iResolution declared by hand; a rotated-square tiling.
// entry: Shadertoy mainImage (picked before main)
// licence: MIT (bandlimit authors)
uniform vec3 iResolution;
uniform float iTime;

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 uv = fragCoord / iResolution.y * 6.0;
    vec2 f = fract(uv) - 0.5;
    float d = abs(f.x) + abs(f.y);
    float diamond = smoothstep(0.42, 0.4, d);
    fragColor = vec4(mix(vec3(0.2, 0.1, 0.3), vec3(0.3, 0.9, 0.7), diamond), 1.0);
}

void main() {
    mainImage(gl_FragColor, gl_FragCoord.xy);
}

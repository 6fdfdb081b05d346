// threejs_material_rings: a three.js-style material: uniform opacity and diffuse colour,
// concentric rings of sin(distance), linear-to-sRGB pow at the end.
// entry: plain main() with uniforms, gl_FragCoord, gl_FragColor
// licence: MIT (bandlimit authors)
uniform vec3 diffuse;
uniform float opacity;
uniform vec2 u_resolution;  // three.js users name it "resolution"; this name the renderer fills

void main() {
    vec2 uv = gl_FragCoord.xy / u_resolution - 0.5;
    float r = length(uv);
    float rings = smoothstep(-0.1, 0.1, sin(r * 60.0));
    vec3 outgoing = mix(diffuse + vec3(0.2, 0.3, 0.5), vec3(0.95), rings);
    outgoing = pow(outgoing, vec3(1.0 / 2.2));
    gl_FragColor = vec4(outgoing, opacity + 1.0);
}

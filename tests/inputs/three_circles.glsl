// A three.js ShaderMaterial: circles on the mesh's UV.
uniform float radius;
varying vec2 vUv;

void main() {
    vec2 cell = fract(vUv * 6.0) - 0.5;
    float r = radius > 0.0 ? radius : 0.3;
    float inside = 1.0 - step(r, length(cell));
    gl_FragColor = vec4(mix(vec3(0.95), vec3(0.8, 0.2, 0.1), inside), 1.0);
}

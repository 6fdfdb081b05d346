// A three.js ShaderMaterial fragment shader: no #version, no precision (three.js adds both),
// the mesh's UV as a varying, cameraPosition as three.js injects it.
varying vec2 vUv;
varying vec3 vNormal;

void main() {
    vec2 q = vUv * 8.0;
    float c = mod(floor(q.x) + floor(q.y), 2.0);
    float light = 0.75 + 0.25 * normalize(vNormal).z;
    gl_FragColor = vec4(mix(vec3(0.1, 0.1, 0.3), vec3(0.9, 0.8, 0.6), c) * light, 1.0);
}

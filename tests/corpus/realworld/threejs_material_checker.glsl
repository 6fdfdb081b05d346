// threejs_material_checker: a three.js ShaderMaterial-style fragment shader: named uniforms
// (time, resolution, colorA, colorB), #define PI, a checker from the screen position.
// three.js passes vUv as a varying; the front end accepts no varyings, so the position comes
// from gl_FragCoord / u_resolution here.
// entry: plain main() with uniforms, gl_FragCoord, gl_FragColor
// licence: MIT (bandlimit authors)
#define PI 3.141592653589793

uniform float time;
uniform vec2 u_resolution;  // three.js users name it "resolution"; this name the renderer fills
uniform vec3 colorA;
uniform vec3 colorB;

void main() {
    vec2 vUv = gl_FragCoord.xy / u_resolution;
    vec2 c = floor(vUv * 8.0);
    float k = mod(c.x + c.y, 2.0);
    vec3 base = mix(colorA + vec3(0.1), colorB + vec3(0.8), k);
    float shine = 0.9 + 0.1 * sin(vUv.x * PI * 4.0 + time);
    gl_FragColor = vec4(base * shine, 1.0);
}

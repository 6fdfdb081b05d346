// A varying the plane has no value for: vertex colours.
varying vec4 vColor;

void main() {
    float s = step(0.5, fract(vColor.r * 10.0));
    gl_FragColor = vec4(vec3(s), 1.0);
}

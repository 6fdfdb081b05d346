// A glossy material lit by six lights: sharp Blinn-Phong highlights (k = 1500) over a
// Lambert base, every view of the sphere sees some of them.
in vec3 vNormal;
out vec4 fragColor;
const vec3 LIGHTS[6] = vec3[6](vec3(0.6, 0.3, 0.74), vec3(-0.7, 0.5, 0.5), vec3(0.2, -0.9, 0.4),
                               vec3(-0.3, -0.4, -0.87), vec3(0.8, -0.5, -0.3), vec3(-0.5, 0.8, -0.33));
void main() {
    vec3 n = normalize(vNormal);
    vec3 c = vec3(0.05, 0.08, 0.2);
    for (int i = 0; i < 6; i++) {
        vec3 l = normalize(LIGHTS[i]);
        float diff = max(dot(n, l), 0.0);
        float spec = pow(max(dot(n, l), 0.0), 1500.0);
        c += vec3(0.12, 0.1, 0.3) * diff + vec3(1.0, 0.95, 0.85) * spec;
    }
    fragColor = vec4(c, 1.0);
}

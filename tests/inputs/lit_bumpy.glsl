// A bump-mapped glossy sphere: the height h(n) = sin(a n.x) sin(a n.y) sin(a n.z) tilts the
// normal by its tangential gradient; three lights with Blinn-Phong lobes (k = 400).
in vec3 vNormal;
out vec4 fragColor;
const float A = 24.0;
const float BUMP = 0.04;
const vec3 LIGHTS[3] = vec3[3](vec3(0.5, 0.6, 0.62), vec3(-0.7, 0.2, 0.68), vec3(0.1, -0.8, 0.59));
void main() {
    vec3 n = normalize(vNormal);
    vec3 s = sin(A * n);
    vec3 c = cos(A * n);
    vec3 g = A * vec3(c.x * s.y * s.z, s.x * c.y * s.z, s.x * s.y * c.z);
    vec3 nb = normalize(n - BUMP * (g - n * dot(n, g)));
    vec3 col = vec3(0.04, 0.05, 0.1);
    for (int i = 0; i < 3; i++) {
        vec3 l = normalize(LIGHTS[i]);
        vec3 h = normalize(l + vec3(0.0, 0.0, 1.0));
        col += vec3(0.25, 0.2, 0.12) * max(dot(nb, l), 0.0);
        col += vec3(0.9) * pow(max(dot(nb, h), 0.0), 400.0);
    }
    fragColor = vec4(col, 1.0);
}

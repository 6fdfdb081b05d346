// perlin_noise_3d_slice: 3D gradient noise sampled on the plane z = time: mod289/permute hash
// chained over three axes, gradients from fract of the hash, trilinear mix with a quintic fade.
// entry: Shadertoy mainImage
// licence: MIT (bandlimit authors)
float mod289(float x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
float permute(float x) { return mod289(((x * 34.0) + 1.0) * x); }

float lattice(vec3 i, vec3 f) {
    float h = permute(permute(permute(mod289(i.x)) + mod289(i.y)) + mod289(i.z));
    vec3 g = fract(vec3(h / 41.0, h / 17.0, h / 7.0)) * 2.0 - 1.0;
    return dot(g, f);
}

float pnoise3(vec3 p) {
    vec3 i = floor(p);
    vec3 f = fract(p);
    vec3 u = f * f * f * (f * (f * 6.0 - 15.0) + 10.0);
    float n000 = lattice(i, f);
    float n100 = lattice(i + vec3(1.0, 0.0, 0.0), f - vec3(1.0, 0.0, 0.0));
    float n010 = lattice(i + vec3(0.0, 1.0, 0.0), f - vec3(0.0, 1.0, 0.0));
    float n110 = lattice(i + vec3(1.0, 1.0, 0.0), f - vec3(1.0, 1.0, 0.0));
    float n001 = lattice(i + vec3(0.0, 0.0, 1.0), f - vec3(0.0, 0.0, 1.0));
    float n101 = lattice(i + vec3(1.0, 0.0, 1.0), f - vec3(1.0, 0.0, 1.0));
    float n011 = lattice(i + vec3(0.0, 1.0, 1.0), f - vec3(0.0, 1.0, 1.0));
    float n111 = lattice(i + vec3(1.0, 1.0, 1.0), f - vec3(1.0, 1.0, 1.0));
    float x00 = mix(n000, n100, u.x);
    float x10 = mix(n010, n110, u.x);
    float x01 = mix(n001, n101, u.x);
    float x11 = mix(n011, n111, u.x);
    return mix(mix(x00, x10, u.y), mix(x01, x11, u.y), u.z);
}

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 uv = fragCoord / iResolution.y * 6.0;
    float n = pnoise3(vec3(uv, iTime * 0.3 + 0.5));
    fragColor = vec4(vec3(0.5 + 0.5 * n), 1.0);
}

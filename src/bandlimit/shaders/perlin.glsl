// perlin — improved Perlin noise (the paper's Table 2, 79 lines, 244 exprs): four octaves of
// 2D gradient noise with Perlin's quintic fade (Perlin 2002), gradients picked through nested
// permutation-table lookups (a const int[256] table: a shuffle of 0..255 with seed 2015, not
// Perlin's published table). Integer conditions pick the gradient; the float work is the fade
// and the interpolation. Every octave is one lattice-noise call, a `noise` site band-limited by
// its Gaussian attenuation; the lookups feed the hash and are never sites.
const int perm[256] = int[256](
    46, 184, 37, 211, 209, 148, 199, 134, 235, 208, 201, 178, 88, 231, 252, 117,
    94, 33, 75, 132, 153, 190, 254, 100, 93, 204, 205, 74, 202, 174, 11, 124,
    197, 12, 52, 230, 131, 112, 236, 17, 227, 183, 66, 38, 233, 31, 212, 19,
    218, 127, 43, 195, 78, 191, 229, 116, 70, 145, 151, 146, 216, 166, 60, 53,
    118, 182, 35, 232, 54, 22, 27, 136, 30, 63, 24, 0, 158, 192, 40, 98,
    237, 89, 172, 157, 95, 243, 164, 223, 109, 77, 241, 102, 133, 181, 214, 2,
    161, 121, 99, 18, 140, 67, 49, 200, 130, 107, 82, 90, 104, 21, 152, 10,
    139, 20, 126, 245, 219, 177, 129, 159, 173, 92, 42, 217, 206, 57, 81, 207,
    165, 113, 185, 128, 62, 41, 86, 250, 138, 135, 169, 196, 186, 188, 4, 58,
    69, 84, 179, 59, 125, 253, 83, 175, 79, 101, 162, 45, 203, 36, 123, 248,
    87, 115, 34, 150, 220, 61, 194, 91, 239, 170, 97, 29, 137, 1, 155, 251,
    72, 163, 255, 26, 247, 244, 234, 119, 160, 108, 85, 193, 240, 111, 39, 242,
    238, 71, 44, 198, 147, 221, 168, 14, 32, 28, 225, 120, 167, 249, 15, 9,
    6, 228, 7, 73, 80, 189, 187, 154, 176, 171, 213, 210, 106, 64, 110, 226,
    8, 5, 224, 156, 142, 56, 143, 141, 55, 23, 47, 114, 76, 122, 105, 144,
    25, 48, 68, 246, 103, 149, 215, 180, 96, 50, 51, 222, 3, 13, 65, 16
);

float fade(float t) {
    return t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
}

float grad(int h, vec2 f) {
    int k = h & 7;
    float u = k < 4 ? f.x : f.y;
    float v = k < 4 ? f.y : f.x;
    float a = (k & 1) == 0 ? u : -u;
    float b = (k & 2) == 0 ? 2.0 * v : -2.0 * v;
    return 0.5 * (a + b);
}

float pnoise(vec2 q) {
    vec2 i = floor(q);
    vec2 f = q - i;
    int x = int(i.x) & 255;
    int y = int(i.y) & 255;
    int a = perm[x] + y;
    int b = perm[(x + 1) & 255] + y;
    int aa = perm[a & 255];
    int ab = perm[(a + 1) & 255];
    int ba = perm[b & 255];
    int bb = perm[(b + 1) & 255];
    float u = fade(f.x);
    float v = fade(f.y);
    float n00 = grad(aa, f);
    float n10 = grad(ba, f - vec2(1.0, 0.0));
    float n01 = grad(ab, f - vec2(0.0, 1.0));
    float n11 = grad(bb, f - vec2(1.0, 1.0));
    return mix(mix(n00, n10, u), mix(n01, n11, u), v);
}

float fbm(vec2 q) {
    float sum = 0.0;
    float amp = 0.5;
    for (int octave = 0; octave < 4; octave++) {
        sum += amp * pnoise(q);
        q = mat2(1.6, 1.2, -1.2, 1.6) * q + vec2(3.1, 1.7);
        amp *= 0.5;
    }
    return sum;
}

vec3 shade(vec2 p) {
    float n = fbm(p * 1.1);
    float t = clamp(0.5 + 1.1 * n, 0.0, 1.0);
    vec3 low = vec3(0.1, 0.18, 0.3);
    vec3 high = vec3(0.92, 0.86, 0.7);
    return mix(low, high, t);
}

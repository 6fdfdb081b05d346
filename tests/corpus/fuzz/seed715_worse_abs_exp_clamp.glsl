// fuzz regression: random_program(715), reduced; fails with `worse`
// reduced:  L2 compiled 0.0389, 1 spp 0.0307, ratio 1.27, non-finite output pixels 0
// original: L2 compiled 0.0667, 1 spp 0.0579, ratio 1.15, non-finite output pixels 0
// found by scripts/fuzz_programs.py at the FuzzSettings defaults (16x16, 3 views, 1024 gt spp)
uniform float iTime;
vec3 shade(vec2 p) {
    vec3 c1 = vec3(p, 0.0);
    c1 = ((abs(p.y) < 1.0) ? vec3(1.0) : c1);
    c1 -= (vec3(iTime) * (iTime - exp(clamp(p.y, -3.0, 3.0))));
    float s3 = 0.0;
    for (int i4 = 0; i4 < 2; i4++) {
        s3 += tanh(p.x);
    }
    return (c1 * s3);
}

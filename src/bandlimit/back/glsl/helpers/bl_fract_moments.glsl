// bl_fract_moments(x, w): (E[f], E[f^2], E[f^3], E[f^4]) for f = fract(X), X ~ N(x, w^2), in
// one pass: the compiler's variance model needs all four, and they share every normal CDF and
// harmonic (four separate helpers cost about three times as much on llvmpipe). Each component
// equals bl_fract, bl_fract_sq, bl_fract_cube, bl_fract_pow4 (same derivation: truncated normal
// moments at the jumps near u = x - floor(x + 1/2) for w <= 0.2, where
// f^k = X^k - [X >= 1] D_k(X - 1) + [X < 0] D_k(X) + [X < -1] D_k(X + 1) with
// D_k(y) = (y + 1)^k - y^k, the rows of D below; three Fourier harmonics above). Of the jumps
// at -1 and 1 only the nearer counts: the other is at least 1 = 5 w away, a tail under 3e-7;
// and from w = 0.2 up the fourth harmonic is under 3e-7 (q^16, q = exp(-2 pi^2 w^2)).
// generic: no
// requires: bl_normpdf bl_tailratio bl_zscore
vec4 bl_fract_moments(float x, float w) {
    float u = x - floor(x + 0.5);
    if (w <= 0.2) {
        float w2 = w * w;
        float u2 = u * u;
        vec4 near = vec4(u, u2 + w2, u * (u2 + 3.0 * w2), u2 * u2 + w2 * (6.0 * u2 + 3.0 * w2));
        // column j holds the coefficient of y^j in D_1 .. D_4
        const mat4 D = mat4(1.0, 1.0, 1.0, 1.0, 0.0, 2.0, 3.0, 4.0, 0.0, 0.0, 3.0, 6.0,
                            0.0, 0.0, 0.0, 4.0);
        float side = u < 0.0 ? -1.0 : 1.0;  // the nearer of the jumps at -1 and 1
        for (int k = 0; k < 2; ++k) {
            float i = float(k) * side;
            float g = i <= 0.0 ? 1.0 : -1.0;  // +1 below a rising jump, -1 above the falling one
            float m = g * (i - u);
            float z = bl_zscore(m, w);
            // Phi(z) and phi(z) from one exp: the tail is phi times its ratio (bl_tailratio)
            float phi = bl_normpdf(z);
            float tail = phi * bl_tailratio(abs(z));
            float t0 = z < 0.0 ? tail : 1.0 - tail;  // E[V^j; V >= 0], V ~ N(m, w^2)
            float t1 = m * t0 + w * phi;
            float t2 = m * t1 + w2 * t0;
            float t3 = m * t2 + 2.0 * w2 * t1;
            near += g * (D * vec4(t0, -g * t1, t2, -g * t3));
        }
        return near;
    }
    float s1 = sin(6.28318530718 * u);
    float c1 = cos(6.28318530718 * u);
    float s2 = 2.0 * s1 * c1;
    float c2 = 2.0 * c1 * c1 - 1.0;
    float s3 = s2 * c1 + c2 * s1;
    float c3 = c2 * c1 - s2 * s1;
    float q = exp(-19.7392088022 * w * w);
    float q4 = q * q * q * q;
    float q9 = q4 * q4 * q;
    return vec4(0.5, 1.0 / 3.0, 0.25, 0.2)
        + q * (vec4(0.0, 0.10132118364, 0.15198177546, 0.17184442052) * c1
               - vec4(0.31830988618, 0.31830988618, 0.26993258453, 0.22155528288) * s1)
        + q4 * (vec4(0.0, 0.02533029591, 0.03799544387, 0.04873572015) * c2
                - vec4(0.15915494309, 0.15915494309, 0.15310778039, 0.14706061768) * s2)
        + q9 * (vec4(0.0, 0.01125790929, 0.01688686394, 0.02213559702) * c3
                - vec4(0.10610329539, 0.10610329539, 0.10431154348, 0.10251979157) * s3);
}

// bl_specular(c, k, t, s, rr, d): the Blinn-Phong lobe max(N'.h, 0)^k averaged over the normals
// of a pixel, N' = normalize(n + delta) with delta ~ N(0, Sigma) in n's tangent plane (Sigma =
// sigma^2 (a a' + b b'), a and b the normal's screen derivatives). With cos^k ~ exp(-k theta^2 / 2)
// near the lobe the average is a Gaussian of covariance I/k + Sigma: a wider, dimmer lobe,
// det(I + k Sigma)^(-1/2) c^(k q), q = (1 + k (t - s / rr)) / det(I + k Sigma), with c = max(n.h, 0),
// t = tr Sigma, s = r' Sigma r for r = h - n (n.h) (rr = |r|^2; r = 0 at the lobe's centre, where
// c^anything = 1) and d = det Sigma. Sigma = 0 gives det = 1, q = 1: exactly pow(c, k).
// generic: no
float bl_specular(float c, float k, float t, float s, float rr, float d) {
    float along = rr > 1e-30 ? s / rr : 0.0;
    float m = 1.0 + k * t + k * k * max(d, 0.0);
    float q = (1.0 + k * max(t - along, 0.0)) / m;
    return inversesqrt(m) * pow(max(c, 0.0), k * q);
}

// bl_fract_moments_cheap(x, w): (E[f], E[f^2], E[f^3], E[f^4]) for f = fract(X), X uniform on
// the box of half-width h = min(sqrt(3) w, 1/2) around x: the variance model's moments under
// the error-cost search's cheap box (bl_fract_cheap's; its first component equals it). With
// u = x - floor(x + 1/2) the box lies in [-1, 1), where f^k = X^k + [X < 0] D_k(X),
// D_k(y) = (y + 1)^k - y^k (the rows of D, as in bl_fract_moments): the uniform's moments
// (half-width h), plus L / 2h times the uniform's mean of D_k over the part of the box
// below 0 (length L, centre c, half-width q). Means of polynomials only, no difference of
// integrals: float32 keeps them at any h. No exp, no branch.
// generic: no
vec4 bl_fract_moments_cheap(float x, float w) {
    float u = x - floor(x + 0.5);
    float h = clamp(1.73205080757 * w, 1e-30, 0.5);
    float h2 = h * h;
    float u2 = u * u;
    // E[X^k] = u^k + C(k, 2) u^(k-2) h^2 / 3 + [k = 4] h^4 / 5
    vec4 m = vec4(u, u2 + h2 * (1.0 / 3.0), u * (u2 + h2), u2 * u2 + h2 * (2.0 * u2 + 0.2 * h2));
    float len = clamp(h - u, 0.0, 2.0 * h);
    float q = 0.5 * len;
    float c = u - h + q;
    float c2 = c * c;
    float q2 = q * q;
    // column j holds the coefficient of y^j in D_1 .. D_4
    const mat4 D = mat4(1.0, 1.0, 1.0, 1.0, 0.0, 2.0, 3.0, 4.0, 0.0, 0.0, 3.0, 6.0,
                        0.0, 0.0, 0.0, 4.0);
    vec4 y = vec4(1.0, c, c2 + q2 * (1.0 / 3.0), c * (c2 + q2));
    return m + (len * (0.5 / h)) * (D * y);
}

// bl_gabor(mu, alpha, k, phase, jx, jy): the Gabor kernel exp(-alpha |d|^2) cos(k.d + phase)
// convolved with a Gaussian d ~ N(mu, S), S = jx jx^T + jy jy^T (the slopes of d along the
// screen axes times sigma): det(I + 2 alpha S)^(-1/2) exp(-alpha mu.M mu - k.M S k / 2)
// cos(k.M mu + phase), M = (I + 2 alpha S)^(-1). det >= 1, so nothing divides by zero; S = 0
// gives the kernel itself.
// generic: no
float bl_gabor(vec2 mu, float alpha, vec2 k, float phase, vec2 jx, vec2 jy) {
    float s11 = jx.x * jx.x + jy.x * jy.x;
    float s12 = jx.x * jx.y + jy.x * jy.y;
    float s22 = jx.y * jx.y + jy.y * jy.y;
    float a11 = 1.0 + 2.0 * alpha * s11;
    float a12 = 2.0 * alpha * s12;
    float a22 = 1.0 + 2.0 * alpha * s22;
    // det(I + 2aS) = 1 + 2a tr S + 4a^2 det S, det S = det[jx jy]^2: no cancellation
    float cross = jx.x * jy.y - jx.y * jy.x;
    float det = 1.0 + 2.0 * alpha * (s11 + s22) + 4.0 * alpha * alpha * cross * cross;
    vec2 m = vec2(a22 * mu.x - a12 * mu.y, a11 * mu.y - a12 * mu.x) / det;
    vec2 sk = vec2(s11 * k.x + s12 * k.y, s12 * k.x + s22 * k.y);
    vec2 msk = vec2(a22 * sk.x - a12 * sk.y, a11 * sk.y - a12 * sk.x) / det;
    return exp(-alpha * dot(mu, m) - 0.5 * dot(k, msk)) * cos(dot(k, m) + phase) * inversesqrt(det);
}

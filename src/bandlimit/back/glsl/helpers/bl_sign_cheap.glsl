// bl_sign_cheap(x, w): sign(x) under the Epanechnikov kernel of standard deviation w:
// 2 smoothstep(-a, a, x) - 1, a = sqrt(5) w (bl_step_cheap); within 0.063 of erf(x / (w sqrt 2)).
T bl_sign_cheap(T x, T w) {
    T a = max(2.2360679775 * w, T(1e-30));
    return 2.0 * smoothstep(-a, a, x) - 1.0;
}

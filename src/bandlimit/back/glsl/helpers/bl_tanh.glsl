// bl_tanh(x, w): tanh(x) band-limited, approximately. tanh has no closed form under a Gaussian,
// but its minimax fit tanh(x) ~ sum_k a_k erf(c_k x) (five terms, |error| <= 1.4e-6) does:
// E[erf(c X)] = erf(c x / sqrt(1 + 2 c^2 w^2)) for X ~ N(x, w^2). The smoothed sum is within
// the fit's error of E[tanh X] for every x and w (a Gaussian average never increases a sup
// norm); w = 0 gives the fit itself, w -> inf the mean 0, and x up to 1e4 saturates erf to +-1.
// requires: bl_erf
T bl_tanh(T x, T w) {
    T w2 = 2.0 * w * w;
    return 0.0239509103 * bl_erf(0.4134622327 * x * inversesqrt(1.0 + 0.1709510179 * w2))
         + 0.2082213635 * bl_erf(0.5822541111 * x * inversesqrt(1.0 + 0.3390198499 * w2))
         + 0.4276632312 * bl_erf(0.8150420019 * x * inversesqrt(1.0 + 0.6642934649 * w2))
         + 0.2951376313 * bl_erf(1.135550016 * x * inversesqrt(1.0 + 1.289473839 * w2))
         + 0.04502686372 * bl_erf(1.585028039 * x * inversesqrt(1.0 + 2.512313885 * w2));
}

// bl_tanh_dx(x, w): d/dx of bl_tanh: sum_k a_k (2/sqrt pi) s_k exp(-(s_k x)^2),
// s_k = c_k / sqrt(1 + 2 c_k^2 w^2) (the same fit; finite for w = 0 and |x| up to 1e4).
T bl_tanh_dx(T x, T w) {
    T w2 = 2.0 * w * w;
    T total = T(0.0);
    T s;
    s = 0.4134622327 * inversesqrt(1.0 + 0.1709510179 * w2);
    total += 0.02702570822 * s * exp(-(s * x) * (s * x));
    s = 0.5822541111 * inversesqrt(1.0 + 0.3390198499 * w2);
    total += 0.2349526487 * s * exp(-(s * x) * (s * x));
    s = 0.8150420019 * inversesqrt(1.0 + 0.6642934649 * w2);
    total += 0.4825662806 * s * exp(-(s * x) * (s * x));
    s = 1.135550016 * inversesqrt(1.0 + 1.289473839 * w2);
    total += 0.3330271546 * s * exp(-(s * x) * (s * x));
    s = 1.585028039 * inversesqrt(1.0 + 2.512313885 * w2);
    total += 0.05080737498 * s * exp(-(s * x) * (s * x));
    return total;
}

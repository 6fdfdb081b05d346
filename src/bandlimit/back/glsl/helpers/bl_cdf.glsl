// bl_cdf(z): the standard normal CDF Phi(z) to |error| < 3e-7 from one bl_normtail: the sign
// picks the tail. Cheaper than bl_normcdf, without its relative accuracy in the lower tail.
// requires: bl_normtail
T bl_cdf(T z) {
    T q = bl_normtail(abs(z));
    return mix(q, 1.0 - q, BT(step(0.0, z)));
}

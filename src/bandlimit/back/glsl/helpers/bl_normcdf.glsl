// bl_normcdf(z): the standard normal CDF, 0.5 * erfc(-z / sqrt(2)): relative accuracy in the
// lower tail, absolute accuracy 1e-7 everywhere.
// requires: bl_erfc
T bl_normcdf(T z) {
    return 0.5 * bl_erfc(-0.70710678119 * z);
}

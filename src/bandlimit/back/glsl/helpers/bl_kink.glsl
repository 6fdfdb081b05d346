// bl_kink(y, w): E[max(Y, 0)] - max(y, 0) for Y ~ N(y, w^2), the smoothing excess of a unit
// ramp: w phi(z) - |y| Phi(-|z|). Adding it to the plain ramp avoids the cancellation of
// y Phi(z) + w phi(z) - y when |y| >> w.
// requires: bl_normcdf bl_normpdf bl_zscore
T bl_kink(T y, T w) {
    T z = bl_zscore(y, w);
    return w * bl_normpdf(z) - abs(y) * bl_normcdf(-abs(z));
}

// bl_tailratio(z): (1 - Phi(z)) / phi(z) for z >= 0 as bl_normtail fits it (Abramowitz &
// Stegun 26.2.17): a quintic in t = 1 / (1 + 0.2316419 z), no exp; for helpers that need the
// density and the tail of one z (bl_step_vd).
T bl_tailratio(T z) {
    T t = 1.0 / (1.0 + 0.2316419 * z);
    return t * (0.319381530 + t * (-0.356563782 + t * (1.781477937
        + t * (-1.821255978 + t * 1.330274429))));
}

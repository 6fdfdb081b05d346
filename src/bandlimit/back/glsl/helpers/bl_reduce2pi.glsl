// bl_reduce2pi(x): x - 2 pi k in [-pi, pi], Cody-Waite with a three-part 2 pi (the first part
// has 8 significant bits, so k * 6.28125 is exact for |x| < 5e4): keeps sin/cos accurate to
// 1e-6 at |x| = 1e4 on GPUs whose own sin reduces poorly.
T bl_reduce2pi(T x) {
    T k = floor(x * 0.15915494309 + 0.5);
    return ((x - k * 6.28125) - k * 0.0019353071693331) - k * 1.0253131677e-11;
}

// while_loop: a while loop with a compile-time bound and a manual counter, plus a do-free
// accumulation of a geometric series of sines.
float shade(vec2 p) {
    int i = 0;
    float acc = 0.0;
    float scale = 1.0;
    while (i < 4) {
        acc += sin(p.x * scale + float(i)) * cos(p.y * scale) / scale;
        scale *= 2.0;
        i += 1;
    }
    return 0.5 + 0.35 * acc;
}

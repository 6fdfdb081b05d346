// counter_loops: while and do-while loops over counters declared outside, continue, constant break
float shade(vec2 p) {
    int i = 0;
    float s = 0.0;
    while (i < 6) {
        i++;
        if (i == 2) continue;
        s += fract(p.x * float(i));
    }
    int j = 10;
    do {
        s += 0.01 * float(j);
        j -= 3;
        if (j < 0) break;
    } while (true);
    return s / 6.0;
}

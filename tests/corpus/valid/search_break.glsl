// search_break: a loop that exits early with `break` and skips with `continue`; the first
// of eight bands whose sine exceeds a threshold picks the colour.
vec3 shade(vec2 p) {
    float found = -1.0;
    for (int k = 0; k < 8; k++) {
        if (k == 3) {
            continue;
        }
        float s = sin(p.x * float(k + 1) * 0.7 + p.y);
        if (s > 0.6) {
            found = float(k);
            break;
        }
    }
    return found < 0.0 ? vec3(0.1) : vec3(found / 7.0, 1.0 - found / 7.0, 0.5);
}

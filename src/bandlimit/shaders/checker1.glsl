// checker1 — the paper's Listing 1: a checkerboard from floor alone, exactly band-limited by
// composition (linear combinations of floor, products over disjoint dimensions).
vec3 shade(vec2 p) {
    float ss = floor(p.x + 0.5) - floor(p.x);
    float tt = floor(p.y + 0.5) - floor(p.y);
    return vec3(ss * tt + (1.0 - ss) * (1.0 - tt));
}

// checker2 — the paper's Listing 2: a black-and-white checkerboard built from step and fract.
// Function composition (step of fract) is what makes it hard to band-limit exactly.
vec3 shade(vec2 p) {
    float ss = step(fract(p.x), 0.5);
    float tt = step(fract(p.y), 0.5);
    return vec3(ss * tt + (1.0 - ss) * (1.0 - tt));
}

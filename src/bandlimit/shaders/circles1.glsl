// circles1 — the paper's Listing 3: an infinite grid of circles. Replacing every site with its
// band-limited form is the paper's failure case; the search keeps only the step.
vec3 shade(vec2 p) {
    float ss = fract(p.x * 10.0) - 0.5;
    float tt = fract(p.y * 10.0) - 0.5;
    return vec3(step(ss * ss + tt * tt, 0.2));
}

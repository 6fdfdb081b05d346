// brick_basketweave: basket weave: the parity of the 2x2 block swaps x and y inside the tile.
// entry: vec3 shade(vec2 p)
// licence: MIT (bandlimit authors)
vec3 shade(vec2 p) {
    vec2 st = p * 1.5;
    vec2 block = floor(st);
    vec2 f = fract(st);
    if (mod(block.x + block.y, 2.0) > 0.5) {
        f = f.yx;
    }
    float strip = fract(f.y * 3.0);
    float body = step(0.1, strip) * step(0.05, f.x) * step(f.x, 0.95);
    vec3 col = mix(vec3(0.3, 0.2, 0.1), vec3(0.8, 0.65, 0.4), body);
    return col;
}

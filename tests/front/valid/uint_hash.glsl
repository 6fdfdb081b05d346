// uint_hash: integer hashing with uint arithmetic, shifts, xor and bit masks
#version 330
uint pcg(uint v) {
    uint state = v * 747796405u + 2891336453u;
    uint word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
    return (word >> 22u) ^ word;
}

float shade(vec2 p) {
    uvec2 c = uvec2(ivec2(floor(p * 8.0)) + 64);
    uint h = pcg(c.x + pcg(c.y));
    return float(h & 1023u) / 1023.0;
}

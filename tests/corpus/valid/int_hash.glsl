// int_hash: white noise per cell from an integer hash (uint multiply, xor, shifts, masks)
// and floatBitsToUint/uintBitsToFloat to build a float in [1, 2).
uint mixbits(uint x) {
    x ^= x >> 16u;
    x *= 0x7feb352du;
    x ^= x >> 15u;
    x *= 0x846ca68bu;
    x ^= x >> 16u;
    return x;
}

vec3 shade(vec2 p) {
    uvec2 c = uvec2(ivec2(floor(p * 2.0)) + 4096);
    uint h = mixbits(c.x + mixbits(c.y));
    float unit = uintBitsToFloat((h >> 9u) | 0x3f800000u) - 1.0;
    float g = float(h & 255u) / 255.0;
    return vec3(unit, g, float((h >> 8u) & 255u) / 255.0);
}

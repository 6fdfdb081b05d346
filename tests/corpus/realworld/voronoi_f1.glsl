// voronoi_f1: cellular noise F1: the distance to the nearest feature point, 3x3 neighbour loop.
// entry: vec3 shade(vec2 p)
// licence: MIT (bandlimit authors)
vec2 random2(vec2 p) {
    return fract(sin(vec2(dot(p, vec2(127.1, 311.7)), dot(p, vec2(269.5, 183.3)))) * 43758.5453);
}

vec3 shade(vec2 p) {
    vec2 st = p * 2.0;
    vec2 i_st = floor(st);
    vec2 f_st = fract(st);
    float m_dist = 1.0;
    for (int y = -1; y <= 1; y++) {
        for (int x = -1; x <= 1; x++) {
            vec2 neighbor = vec2(float(x), float(y));
            vec2 point = random2(i_st + neighbor);
            vec2 diff = neighbor + point - f_st;
            m_dist = min(m_dist, length(diff));
        }
    }
    vec3 color = vec3(m_dist);
    color += 1.0 - step(0.02, m_dist);
    return color;
}

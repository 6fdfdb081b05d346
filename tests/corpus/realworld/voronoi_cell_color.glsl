// voronoi_cell_color: Voronoi cells flat-coloured by the nearest point's hash (the point's id
// carried out of the loop).
// entry: plain main() with u_resolution, gl_FragCoord, gl_FragColor
// licence: MIT (bandlimit authors)
#ifdef GL_ES
precision mediump float;
#endif

uniform vec2 u_resolution;

vec2 random2(vec2 p) {
    return fract(sin(vec2(dot(p, vec2(127.1, 311.7)), dot(p, vec2(269.5, 183.3)))) * 43758.5453);
}

void main() {
    vec2 st = gl_FragCoord.xy / u_resolution.xy * 5.0;
    vec2 i_st = floor(st);
    vec2 f_st = fract(st);
    float m_dist = 10.0;
    vec2 m_point = vec2(0.0);
    for (int j = -1; j <= 1; j++) {
        for (int i = -1; i <= 1; i++) {
            vec2 neighbor = vec2(float(i), float(j));
            vec2 point = random2(i_st + neighbor);
            float dist = length(neighbor + point - f_st);
            if (dist < m_dist) {
                m_dist = dist;
                m_point = point;
            }
        }
    }
    vec3 color = vec3(0.3 + 0.7 * m_point.x, 0.4 + 0.5 * m_point.y, 0.8);
    color -= step(0.7, abs(sin(30.0 * m_dist))) * 0.1;
    gl_FragColor = vec4(color, 1.0);
}

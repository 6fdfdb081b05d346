// raymarch_sdf: Shadertoy-style sphere tracing with a dynamic break, structs and early return
struct Hit { float t; float id; };

float sdSphere(vec3 p, float r) { return length(p) - r; }
float sdBox(vec3 p, vec3 b) { vec3 q = abs(p) - b; return length(max(q, 0.0)) + min(max(q.x, max(q.y, q.z)), 0.0); }

Hit map(vec3 p) {
    float a = sdSphere(p - vec3(-0.6, 0.0, 0.0), 0.5);
    float b = sdBox(p - vec3(0.6, 0.0, 0.0), vec3(0.4));
    if (a < b) return Hit(a, 1.0);
    return Hit(b, 2.0);
}

Hit march(vec3 ro, vec3 rd) {
    float t = 0.0;
    for (int i = 0; i < 48; i++) {
        Hit h = map(ro + rd * t);
        if (h.t < 0.001) return Hit(t, h.id);
        t += h.t;
        if (t > 8.0) break;
    }
    return Hit(t, 0.0);
}

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 uv = (2.0 * fragCoord - iResolution.xy) / iResolution.y;
    vec3 ro = vec3(0.0, 0.0, -3.0);
    vec3 rd = normalize(vec3(uv, 1.5));
    Hit h = march(ro, rd);
    vec3 col = vec3(0.1);
    if (h.id > 0.5) {
        col = h.id < 1.5 ? vec3(0.9, 0.4, 0.2) : vec3(0.2, 0.5, 0.9);
        col *= 1.0 - 0.15 * h.t;
    }
    fragColor = vec4(col, 1.0);
}

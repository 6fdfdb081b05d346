// bl_minc(v): the smallest component (with bl_maxc: which regimes of a split helper to compute).
// generic: no
float bl_minc(float v) { return v; }
float bl_minc(vec2 v) { return min(v.x, v.y); }
float bl_minc(vec3 v) { return min(min(v.x, v.y), v.z); }
float bl_minc(vec4 v) { return min(min(v.x, v.y), min(v.z, v.w)); }

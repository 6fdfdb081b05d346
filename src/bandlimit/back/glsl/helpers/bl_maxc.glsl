// bl_maxc(v): the largest component (loop bounds of componentwise series).
// generic: no
float bl_maxc(float v) { return v; }
float bl_maxc(vec2 v) { return max(v.x, v.y); }
float bl_maxc(vec3 v) { return max(max(v.x, v.y), v.z); }
float bl_maxc(vec4 v) { return max(max(v.x, v.y), max(v.z, v.w)); }

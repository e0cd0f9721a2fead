// Triangle / axis-aligned box overlap (Akenine-Möller's separating-axis test). The same algorithm as
// engine/cpu/Voxelizer.cpp, so the GPU and the CPU reference agree on which voxels a triangle touches.
bool axisSeparates(vec3 axis, vec3 v0, vec3 v1, vec3 v2, vec3 h) {
    float p0 = dot(axis, v0), p1 = dot(axis, v1), p2 = dot(axis, v2);
    float r = dot(h, abs(axis));
    return min(p0, min(p1, p2)) > r || max(p0, max(p1, p2)) < -r;
}

bool triangleOverlapsBox(vec3 a, vec3 b, vec3 c, vec3 center, vec3 h) {
    vec3 v0 = a - center, v1 = b - center, v2 = c - center;
    // Box faces.
    if (min(v0.x, min(v1.x, v2.x)) > h.x || max(v0.x, max(v1.x, v2.x)) < -h.x) return false;
    if (min(v0.y, min(v1.y, v2.y)) > h.y || max(v0.y, max(v1.y, v2.y)) < -h.y) return false;
    if (min(v0.z, min(v1.z, v2.z)) > h.z || max(v0.z, max(v1.z, v2.z)) < -h.z) return false;
    // Triangle plane.
    vec3 e0 = v1 - v0, e1 = v2 - v1, e2 = v0 - v2;
    vec3 n = cross(e0, e1);
    if (abs(dot(n, v0)) > dot(h, abs(n))) return false;
    // Edge cross products.
    vec3 edges[3] = vec3[3](e0, e1, e2);
    for (int i = 0; i < 3; ++i) {
        if (axisSeparates(vec3(0.0, -edges[i].z, edges[i].y), v0, v1, v2, h)) return false;
        if (axisSeparates(vec3(edges[i].z, 0.0, -edges[i].x), v0, v1, v2, h)) return false;
        if (axisSeparates(vec3(-edges[i].y, edges[i].x, 0.0), v0, v1, v2, h)) return false;
    }
    return true;
}

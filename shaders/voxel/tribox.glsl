// Triangle / axis-aligned box overlap: the separating-axis test of engine/cpu/Voxelizer.cpp (Akenine-Möller:
// the 3 box axes, the triangle's plane and the 9 edge cross products), set up once per triangle (Schwarz &
// Seidel 2010, "Fast parallel surface and solid voxelization on GPUs"): the edge axes become three edge
// functions in each of the three axis projections, so that a voxel costs a handful of dot products. Boxes are
// unit voxels grown by `slack` on every side; z is the column axis, so the xy test holds for a whole column.
struct TriangleBoxTest {
    vec3 n;                  // the triangle's normal (unnormalized)
    float d1, d2;            // the plane test's offsets
    vec3 exy0, exy1, exy2;   // per edge: the normal (xy) and offset (z) of its xy-projection edge function
    vec3 eyz0, eyz1, eyz2;
    vec3 ezx0, ezx1, ezx2;
    vec4 xyBounds;           // the triangle's xy extent: min.xy, max.xy
    vec2 zRange;             // its z extent
    float size;              // the grown box's side
    vec2 slope;              // dz/dx, dz/dy of the triangle's plane (|slope| <= 1 when z is dominant)
};

vec3 edgeFunction(vec2 a, vec2 b, float orient, float size) {
    vec2 e = b - a;
    vec2 ne = vec2(-e.y, e.x) * orient;
    return vec3(ne, -dot(ne, a) + max(0.0, size * ne.x) + max(0.0, size * ne.y));
}

TriangleBoxTest setupTriangleBoxTest(vec3 a, vec3 b, vec3 c, float slack) {
    TriangleBoxTest t;
    float size = 1.0 + 2.0 * slack;
    t.n = cross(b - a, c - b);
    vec3 corner = vec3(t.n.x > 0.0 ? size : 0.0, t.n.y > 0.0 ? size : 0.0, t.n.z > 0.0 ? size : 0.0);
    t.d1 = dot(t.n, corner - a);
    t.d2 = dot(t.n, vec3(size) - corner - a);
    float sz = t.n.z >= 0.0 ? 1.0 : -1.0, sx = t.n.x >= 0.0 ? 1.0 : -1.0, sy = t.n.y >= 0.0 ? 1.0 : -1.0;
    t.exy0 = edgeFunction(a.xy, b.xy, sz, size);
    t.exy1 = edgeFunction(b.xy, c.xy, sz, size);
    t.exy2 = edgeFunction(c.xy, a.xy, sz, size);
    t.eyz0 = edgeFunction(a.yz, b.yz, sx, size);
    t.eyz1 = edgeFunction(b.yz, c.yz, sx, size);
    t.eyz2 = edgeFunction(c.yz, a.yz, sx, size);
    t.ezx0 = edgeFunction(a.zx, b.zx, sy, size);
    t.ezx1 = edgeFunction(b.zx, c.zx, sy, size);
    t.ezx2 = edgeFunction(c.zx, a.zx, sy, size);
    t.xyBounds = vec4(min(a.xy, min(b.xy, c.xy)), max(a.xy, max(b.xy, c.xy)));
    t.zRange = vec2(min(a.z, min(b.z, c.z)), max(a.z, max(b.z, c.z)));
    t.size = size;
    vec3 tn = cross(b - a, c - a);
    t.slope = -tn.xy / tn.z;
    return t;
}

bool edgeInside(vec3 e, vec2 p) { return dot(e.xy, p) + e.z >= 0.0; }

// The column's part of the test: the box axes x and y and the xy projection (the column's grown box has its
// min corner at p). The edge functions alone do not separate a box beside the triangle's bounds.
bool columnOverlaps(TriangleBoxTest t, vec2 p) {
    if (any(greaterThan(t.xyBounds.xy, p + t.size)) || any(lessThan(t.xyBounds.zw, p))) return false;
    return edgeInside(t.exy0, p) && edgeInside(t.exy1, p) && edgeInside(t.exy2, p);
}

// The rest for the voxel whose grown box has its min corner at p (a column that passed columnOverlaps).
bool voxelOverlaps(TriangleBoxTest t, vec3 p) {
    if (t.zRange.x > p.z + t.size || t.zRange.y < p.z) return false;
    float np = dot(t.n, p);
    if ((np + t.d1) * (np + t.d2) > 0.0) return false;
    return edgeInside(t.eyz0, p.yz) && edgeInside(t.eyz1, p.yz) && edgeInside(t.eyz2, p.yz) &&
           edgeInside(t.ezx0, p.zx) && edgeInside(t.ezx1, p.zx) && edgeInside(t.ezx2, p.zx);
}

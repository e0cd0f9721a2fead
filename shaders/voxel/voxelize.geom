// Voxelization, one draw of the whole scene: each triangle is projected along the dominant axis of its
// normal (so its projection has the largest area) onto a resolution^2 viewport. In conservative mode the
// projected triangle is enlarged by half a pixel (Hertel et al. 2009: edges moved out by the pixel's
// half-diagonal in L-infinity) and clipped to its bounding box grown by half a pixel, so that every pixel whose
// square the triangle touches gets a fragment and the enlarged corners stay bounded for thin slivers.
#define SVOGI_NO_CHILD
#include "octree.glsl"

layout(triangles) in;
layout(triangle_strip, max_vertices = 9) out;

layout(location = 0) in vec3 vGrid[];
layout(location = 1) in vec3 vNormal[];
layout(location = 2) in vec2 vUv[];
layout(location = 3) flat in uint vMaterial[];

layout(location = 0) out vec3 gNormal;
layout(location = 1) out vec2 gUv;
layout(location = 2) flat out uint gMaterial;
layout(location = 3) flat out uint gAxis;      // 0: x dominant, 1: y, 2: z
layout(location = 4) flat out vec3 gTri0;      // the triangle in swizzled voxel coordinates
layout(location = 5) flat out vec3 gTri1;
layout(location = 6) flat out vec3 gTri2;
layout(location = 7) flat out vec4 gBox;       // pixel-space bounds of the triangle (min.xy, max.xy)

vec3 swizzle(vec3 p, uint axis) {
    return axis == 0u ? p.yzx : (axis == 1u ? p.zxy : p);
}

vec3 tri[3];
vec2 p2[3];

// Interpolates the vertex attributes at a 2-D point of the projected plane (barycentrics extrapolate
// outside the triangle, which is what the enlarged corners need).
void emitAt(vec2 q, float area2) {
    float l1 = ((q.x - p2[0].x) * (p2[2].y - p2[0].y) - (q.y - p2[0].y) * (p2[2].x - p2[0].x)) / area2;
    float l2 = ((p2[1].x - p2[0].x) * (q.y - p2[0].y) - (p2[1].y - p2[0].y) * (q.x - p2[0].x)) / area2;
    float l0 = 1.0 - l1 - l2;
    gNormal = l0 * vNormal[0] + l1 * vNormal[1] + l2 * vNormal[2];
    gUv = l0 * vUv[0] + l1 * vUv[1] + l2 * vUv[2];
    gl_Position = vec4(q / float(octree.resolution) * 2.0 - 1.0, 0.0, 1.0);
    EmitVertex();
}

void main() {
    vec3 n = cross(vGrid[1] - vGrid[0], vGrid[2] - vGrid[0]);
    vec3 an = abs(n);
    if (max(an.x, max(an.y, an.z)) <= 0.0) return;  // degenerate triangle
    uint axis = an.x >= an.y && an.x >= an.z ? 0u : (an.y >= an.z ? 1u : 2u);
    for (int i = 0; i < 3; ++i) {
        tri[i] = swizzle(vGrid[i], axis);
        p2[i] = tri[i].xy;
    }
    float area2 = (p2[1].x - p2[0].x) * (p2[2].y - p2[0].y) - (p2[2].x - p2[0].x) * (p2[1].y - p2[0].y);
    if (area2 == 0.0) return;

    gMaterial = vMaterial[0];
    gAxis = axis;
    gTri0 = tri[0];
    gTri1 = tri[1];
    gTri2 = tri[2];
    vec2 lo = min(p2[0], min(p2[1], p2[2])) - 0.501, hi = max(p2[0], max(p2[1], p2[2])) + 0.501;
    gBox = vec4(lo, hi);

    if (SVOGI_VOXELIZE_THIN != 0) {  // thin: plain rasterization, one voxel per covered pixel centre
        for (int i = 0; i < 3; ++i) emitAt(p2[i], area2);
        EndPrimitive();
        return;
    }

    // Edge lines a*x + b*y + c = 0 with the interior negative, each moved out by half a pixel (L-inf).
    float s = area2 > 0.0 ? 1.0 : -1.0;
    vec3 lines[3];
    for (int i = 0; i < 3; ++i) {
        vec2 a = p2[i], b = p2[(i + 1) % 3];
        vec2 nrm = s * vec2(b.y - a.y, a.x - b.x);
        lines[i] = vec3(nrm, -dot(nrm, a) - 0.501 * (abs(nrm.x) + abs(nrm.y)));  // a hair over half: ties
    }
    // Enlarged triangle: intersections of consecutive moved edges.
    vec2 poly[9];
    int count = 0;
    for (int i = 0; i < 3; ++i) {
        vec3 h = cross(lines[(i + 2) % 3], lines[i]);
        poly[count++] = abs(h.z) > 1e-12 ? h.xy / h.z : p2[i];
    }
    // Usually the enlarged corners stay close, and the fragment shader discards the pixels beyond the box.
    // Thin slivers push a corner far out: only then clip to the box (it bounds the pixels rasterized).
    vec2 reach = max(max(abs(poly[0] - clamp(poly[0], lo, hi)), abs(poly[1] - clamp(poly[1], lo, hi))),
                     abs(poly[2] - clamp(poly[2], lo, hi)));
    if (max(reach.x, reach.y) < 4.0) {
        for (int i = 0; i < 3; ++i) emitAt(poly[i], area2);
        EndPrimitive();
        return;
    }
    // Clip to the grown bounding box (Sutherland-Hodgman, one box side at a time).
    for (int side = 0; side < 4; ++side) {
        vec2 inPoly[9];
        int inCount = count;
        for (int i = 0; i < count; ++i) inPoly[i] = poly[i];
        count = 0;
        int a = side & 1;               // 0: x, 1: y
        bool keepBelow = side >= 2;     // sides 0,1: keep >= lo; 2,3: keep <= hi
        float bound = keepBelow ? hi[a] : lo[a];
        for (int i = 0; i < inCount && count < 8; ++i) {
            vec2 cur = inPoly[i], nxt = inPoly[(i + 1) % inCount];
            float dc = keepBelow ? bound - cur[a] : cur[a] - bound;
            float dn = keepBelow ? bound - nxt[a] : nxt[a] - bound;
            if (dc >= 0.0) poly[count++] = cur;
            if ((dc >= 0.0) != (dn >= 0.0)) poly[count++] = mix(cur, nxt, dc / (dc - dn));
        }
        if (count < 3) return;
    }
    // The convex polygon as a strip: 0, 1, n-1, 2, n-2, ...
    int lo_i = 1, hi_i = count - 1;
    emitAt(poly[0], area2);
    for (int k = 1; k < count; ++k) {
        if ((k & 1) == 1) emitAt(poly[lo_i++], area2);
        else emitAt(poly[hi_i--], area2);
    }
    EndPrimitive();
}

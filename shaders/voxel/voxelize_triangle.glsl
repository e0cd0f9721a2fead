// The compute voxelizer's view of one triangle: read from the scene's vertex and index buffers, projected
// along the dominant axis of its normal exactly as voxel/voxelize.geom projects it, with the columns of the
// projected plane that its voxels can lie above.
layout(std430, binding = kSsboSceneVertices) readonly buffer VertexBlock { float vertexWords[]; };
layout(std430, binding = kSsboSceneIndices) readonly buffer IndexBlock { uint sceneIndices[]; };

struct VoxelTriangle {
    vec3 t0, t1, t2;  // swizzled voxel coordinates (z: the dominant axis)
    uint axis;        // 0: x dominant, 1: y, 2: z
    uint material;
    vec3 n0, n1, n2;
    vec2 uv0, uv1, uv2;
    float area2;      // twice the projected triangle's signed area
    ivec2 lo, hi;     // the columns (inclusive) whose voxels the triangle can touch
};

vec3 vertexVec3(uint v, uint word) {
    uint b = v * kVertexWords + word;
    return vec3(vertexWords[b], vertexWords[b + 1u], vertexWords[b + 2u]);
}

vec3 swizzleAxis(vec3 p, uint axis) { return axis == 0u ? p.yzx : (axis == 1u ? p.zxy : p); }

bool loadTriangle(uint triangle, out VoxelTriangle T) {
    uint i0 = sceneIndices[3u * triangle], i1 = sceneIndices[3u * triangle + 1u],
         i2 = sceneIndices[3u * triangle + 2u];
    float res = float(octree.resolution);
    // The vertex shader's expression, so that both voxelizers place the triangle identically.
    vec3 g0 = (vertexVec3(i0, kVertexPositionWord) - octree.origin) / octree.side * res;
    vec3 g1 = (vertexVec3(i1, kVertexPositionWord) - octree.origin) / octree.side * res;
    vec3 g2 = (vertexVec3(i2, kVertexPositionWord) - octree.origin) / octree.side * res;
    vec3 an = abs(cross(g1 - g0, g2 - g0));
    if (max(an.x, max(an.y, an.z)) <= 0.0) return false;  // degenerate triangle
    T.axis = an.x >= an.y && an.x >= an.z ? 0u : (an.y >= an.z ? 1u : 2u);
    T.t0 = swizzleAxis(g0, T.axis);
    T.t1 = swizzleAxis(g1, T.axis);
    T.t2 = swizzleAxis(g2, T.axis);
    T.area2 = (T.t1.x - T.t0.x) * (T.t2.y - T.t0.y) - (T.t2.x - T.t0.x) * (T.t1.y - T.t0.y);
    if (T.area2 == 0.0) return false;
    T.material = floatBitsToUint(vertexWords[i0 * kVertexWords + kVertexMaterialWord]);
    T.n0 = vertexVec3(i0, kVertexNormalWord);
    T.n1 = vertexVec3(i1, kVertexNormalWord);
    T.n2 = vertexVec3(i2, kVertexNormalWord);
    uint u0 = i0 * kVertexWords + kVertexUvWord, u1 = i1 * kVertexWords + kVertexUvWord,
         u2 = i2 * kVertexWords + kVertexUvWord;
    T.uv0 = vec2(vertexWords[u0], vertexWords[u0 + 1u]);
    T.uv1 = vec2(vertexWords[u1], vertexWords[u1 + 1u]);
    T.uv2 = vec2(vertexWords[u2], vertexWords[u2 + 1u]);
    // Column x (the square [x, x + 1]) can hold a touched voxel only if the triangle reaches into it, with the
    // overlap test's slack: x from floor(min - slack) to floor(max + slack).
    vec2 pmin = min(T.t0.xy, min(T.t1.xy, T.t2.xy)), pmax = max(T.t0.xy, max(T.t1.xy, T.t2.xy));
    T.lo = ivec2(max(floor(pmin - 1e-3), vec2(0.0)));
    T.hi = ivec2(min(floor(pmax + 1e-3), vec2(res - 1.0)));
    return true;
}

// The barycentric coordinates l1, l2 of column c's centre in the projected triangle (l0 = 1 - l1 - l2).
vec2 columnBarycentrics(VoxelTriangle T, ivec2 c) {
    vec2 q = vec2(c) + 0.5, p0 = T.t0.xy, p1 = T.t1.xy, p2 = T.t2.xy;
    return vec2(((q.x - p0.x) * (p2.y - p0.y) - (q.y - p0.y) * (p2.x - p0.x)) / T.area2,
                ((p1.x - p0.x) * (q.y - p0.y) - (p1.y - p0.y) * (q.x - p0.x)) / T.area2);
}

// Voxelizes the columns lo..hi (inclusive) of the triangle. Attributes are the triangle's plane interpolants
// at each column centre (extrapolated outside it, as the raster path's enlarged triangle has them) with their
// exact per-pixel gradients, which is what the raster path's dFdx/dFdy give for a linear interpolant.
void voxelizeColumns(VoxelTriangle T, ivec2 lo, ivec2 hi) {
    vec2 p0 = T.t0.xy, p1 = T.t1.xy, p2 = T.t2.xy;
    vec2 dl1 = vec2(p2.y - p0.y, -(p2.x - p0.x)) / T.area2;  // d(l1)/dx, d(l1)/dy
    vec2 dl2 = vec2(-(p1.y - p0.y), p1.x - p0.x) / T.area2;
    vec2 uvDx = (T.uv1 - T.uv0) * dl1.x + (T.uv2 - T.uv0) * dl2.x;
    vec2 uvDy = (T.uv1 - T.uv0) * dl1.y + (T.uv2 - T.uv0) * dl2.y;
    const bool thin = kVoxelizeThinMode;
    GpuMaterial m = materials[T.material];  // once per triangle, not per column
#ifdef SVOGI_OCCUPANCY
    // A lower bound on the voxels: an alpha-tested triangle's may all be cut away.
    if (octree.alphaTest != 0u && m.alphaMode == kAlphaMask) return;
#endif
    TriangleBoxTest box = setupTriangleBoxTest(T.t0, T.t1, T.t2, kVoxelSlack);
    // In blocks of 4 x 4 columns: first the overlap tests, which find the columns with touched voxels, then the
    // material's values for those alone. llvmpipe runs a loop's body for all its SIMD lanes while any lane is
    // in it, so that values taken inside the first loop would cost a texture read for every column any lane
    // visits, touched or not.
    for (int by = lo.y; by <= hi.y; by += 4)
        for (int bx = lo.x; bx <= hi.x; bx += 4) {
            uint found = 0u;              // bit k: column (bx + k % 4, by + k / 4) holds touched voxels
            uvec2 voxelBits = uvec2(0u);  // its touchedVoxels at bit 3 * (k % 8) of word k / 8
            for (int k = 0; k < 16; ++k) {
                ivec2 c = ivec2(bx + (k & 3), by + (k >> 2));
                if (any(greaterThan(c, hi))) continue;
                if (thin) {  // thin: the centres inside only
                    vec2 l = columnBarycentrics(T, c);
                    if (1.0 - l.x - l.y < 0.0 || l.x < 0.0 || l.y < 0.0) continue;
                }
                uint touched = touchedVoxels(box, vec2(c), columnSpan(box, T.t0, vec2(c)));
                if (touched == 0u) continue;
                found |= 1u << k;
                if (k < 8) voxelBits.x |= touched << (3 * k);
                else voxelBits.y |= touched << (3 * (k - 8));
            }
            // One atomic for the block's fragments rather than one per column: every thread shares the counter
            // (the voxelization 20 % faster on llvmpipe). A column of an alpha-tested material may write none
            // (emitColumn returns before), so those take their own places, and the list has no holes.
            uint slot = kOwnSlots;
#ifndef SVOGI_OCCUPANCY
            if (found != 0u && !(octree.alphaTest != 0u && m.alphaMode == kAlphaMask))
                slot = atomicAdd(counters.fragmentCount, uint(bitCount(voxelBits.x) + bitCount(voxelBits.y)));
#endif
            while (found != 0u) {
                int k = findLSB(found);
                found &= found - 1u;
                ivec2 c = ivec2(bx + (k & 3), by + (k >> 2));
                vec2 l = columnBarycentrics(T, c);
                float l0 = 1.0 - l.x - l.y;
                vec3 n = l0 * T.n0 + l.x * T.n1 + l.y * T.n2;
                vec2 uv = l0 * T.uv0 + l.x * T.uv1 + l.y * T.uv2;
                uint touched = ((k < 8 ? voxelBits.x : voxelBits.y) >> (3 * (k & 7))) & 7u;
                emitColumn(T.t0, T.t1, T.t2, T.axis, vec2(c), columnSpan(box, T.t0, vec2(c)), touched, m, n, uv,
                           uvDx, uvDy, slot);
            }
        }
}

// The side (in columns) of the tiles a triangle's columns are cut into, as a shift of kVoxelizeTileSide.
uint tileShift(ivec2 columns) {
    uint shift = 0u;
    while (shift < 16u) {
        ivec2 tiles = (columns + int(kVoxelizeTileSide << shift) - 1) / int(kVoxelizeTileSide << shift);
        if (uint(tiles.x * tiles.y) <= kVoxelizeMaxTiles) break;
        ++shift;
    }
    return shift;
}

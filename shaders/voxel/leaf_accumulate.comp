// Leaf values, part 1: each fragment adds its values to its leaf's integer sums (order-independent).
#define SVOGI_NEED_COUNTERS
#define SVOGI_NEED_FRAGMENTS
#include "build_common.glsl"
#include "accum.glsl"
layout(local_size_x = kGroupSize) in;

void main() {
    uint i = threadIndex();
    if (i >= fragmentsInList()) return;
    uint parent = fragNode[i];
    if (parent == kInvalidNode) return;
    uint tile = childTile(nodeChild[parent]);
    if (tile == 0u || tile >= counters.tileCapacity) return;
    uint leaf = tile * 8u + octantOf(fragmentPos(i));
    VoxelFragment f = fragments[i];
    uvec4 a = (uvec4(f.albedo) >> uvec4(0u, 8u, 16u, 24u)) & 255u;
    int packedNormal = int(f.normal);
    ivec3 n = ivec3(bitfieldExtract(packedNormal, 0, 8), bitfieldExtract(packedNormal, 8, 8), bitfieldExtract(packedNormal, 16, 8));
    uvec3 e = (uvec3(f.emission) >> uvec3(0u, 10u, 20u)) & 1023u;
    atomicAdd(accAlbedoR[leaf], a.x);
    atomicAdd(accAlbedoG[leaf], a.y);
    atomicAdd(accAlbedoB[leaf], a.z);
    atomicAdd(accCoverage[leaf], a.w);
    atomicAdd(accNormalX[leaf], uint(n.x));
    atomicAdd(accNormalY[leaf], uint(n.y));
    atomicAdd(accNormalZ[leaf], uint(n.z));
    if (octree.emissive != 0u && e.x + e.y + e.z != 0u) {  // most surfaces emit nothing: skip three atomics
        atomicAdd(accEmissionR[leaf], e.x);
        atomicAdd(accEmissionG[leaf], e.y);
        atomicAdd(accEmissionB[leaf], e.z);
    }
    atomicAdd(accCount[leaf], 1u);
}

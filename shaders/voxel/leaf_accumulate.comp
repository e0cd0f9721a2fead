// Leaf values, part 1: each fragment adds its values to its leaf's integer sums (order-independent).
#define SVOGI_NEED_COUNTERS
#define SVOGI_NEED_FRAGMENTS
#define SVOGI_NEED_SPILL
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
    // The count first, with the normal's z in the same word: the count before this fragment says whether its
    // values fit the leaf's packed sums. One that does not takes its addition back. The count read is exact
    // for the leaf's first kPackedSumFragments fragments in atomic order: before them no fragment has been
    // taken back, and their z sum at most 257 x 255 < 2^16, so nothing carries into the count; every later
    // fragment reads at least kPackedSumFragments, since only later fragments take anything back. (Exact while
    // fewer than 2^16 - 257 fragments of one leaf are between their two atomics at once.)
    uvec3 nb = uvec3(n + int(kNormalBias));
    uint countZ = (1u << 16) | nb.z;
    if ((atomicAdd(leafSums[leaf].countZ, countZ) >> 16) < kPackedSumFragments) {
        atomicAdd(leafSums[leaf].albedoRG, a.x | (a.y << 16));
        atomicAdd(leafSums[leaf].albedoBA, a.z | (a.w << 16));
        atomicAdd(leafSums[leaf].normalXY, nb.x | (nb.y << 16));
    } else {
        atomicAdd(leafSums[leaf].countZ, 0u - countZ);
        uint s = spillSlot(leaf, true);
        if (s != kNoSpill) {
            atomicAdd(spill[s].count, 1u);
            atomicAdd(spill[s].albedoR, a.x);
            atomicAdd(spill[s].albedoG, a.y);
            atomicAdd(spill[s].albedoB, a.z);
            atomicAdd(spill[s].coverage, a.w);
            atomicAdd(spill[s].normalX, uint(n.x));
            atomicAdd(spill[s].normalY, uint(n.y));
            atomicAdd(spill[s].normalZ, uint(n.z));
        }
    }
#if SVOGI_SCENE_EMITS
    if (e.x + e.y + e.z != 0u) {  // most surfaces emit nothing: skip three atomics
        atomicAdd(leafEmission[leaf].r, e.x);
        atomicAdd(leafEmission[leaf].g, e.y);
        atomicAdd(leafEmission[leaf].b, e.z);
    }
#endif
}

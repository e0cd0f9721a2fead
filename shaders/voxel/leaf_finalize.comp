// Leaf values, part 2: sums to averages with integer rounding (the same bits every build), and the
// leaf's opacity (its coverage: leafCoverage) into its child word.
#define SVOGI_NEED_RANGES
#define SVOGI_NEED_VALUES
#define SVOGI_NEED_COUNTERS
#define SVOGI_NEED_SPILL
#include "build_common.glsl"
#include "accum.glsl"
layout(local_size_x = kGroupSize) in;

// Sums stay below 2^31 (a leaf's values are 8-bit, its count below 2^23), as exactDiv needs.
uint roundedMean(uint sum, uint count) { return exactDiv(sum + count / 2u, count); }

void main() {
    uint r = octree.range;
    uint i = threadIndex();
    if (i >= 8u * ranges[r].tileCount) return;
    uint n = ranges[r].firstTile * 8u + i;
    LeafSums sums = leafSums[n];
    uint countZ = sums.countZ;
    uint count = countZ >> 16;  // of the packed sums: kPackedSumFragments at most
    if (count == 0u) {  // an empty leaf of the tile (init_tiles left its values to this pass)
        nodeChild[n] = 0u;
        nodeAlbedo[n] = 0u;
        nodeNormal[n] = 0u;
#if SVOGI_SCENE_EMITS
        nodeEmission[n] = 0u;
#endif
        return;
    }
    uint rg = sums.albedoRG, ba = sums.albedoBA, nxy = sums.normalXY;
    uvec4 albedoSum = uvec4(rg & 0xFFFFu, rg >> 16, ba & 0xFFFFu, ba >> 16);
    ivec3 normalSum = ivec3(int(nxy & 0xFFFFu), int(nxy >> 16), int(countZ & 0xFFFFu)) - int(count * kNormalBias);
    if (count == kPackedSumFragments) {
        uint s = spillSlot(n, false);  // none for a leaf of exactly kPackedSumFragments, or after a miss (redone)
        if (s != kNoSpill) {
            count += spill[s].count;
            albedoSum += uvec4(spill[s].albedoR, spill[s].albedoG, spill[s].albedoB, spill[s].coverage);
            normalSum += ivec3(int(spill[s].normalX), int(spill[s].normalY), int(spill[s].normalZ));
        }
    }
    vec3 nsum = vec3(normalSum);
    vec3 nrm = nsum / (float(count) * float(kNormalQuant));
    float len = length(nrm);
    uvec4 a = uvec4(roundedMean(albedoSum.x, count), roundedMean(albedoSum.y, count),
                    roundedMean(albedoSum.z, count), leafCoverage(albedoSum.w, count, min(len, 1.0)));
    nodeAlbedo[n] = a.x | (a.y << 8) | (a.z << 16) | (a.w << 24);
    bool emits = false;
#if SVOGI_SCENE_EMITS
    LeafEmissionSums es = leafEmission[n];
    vec3 e = vec3(es.r, es.g, es.b) / (float(count) * float(kEmissionQuant));
    nodeEmission[n] = packRgb9e5(e * octree.maxEmission);
    emits = (es.r | es.g | es.b) != 0u;
#endif
    float agreement = storedLeafAgreement(min(len, 1.0), octree.leafModel, emits);
    nodeNormal[n] = packSnorm4x8(vec4(len > 0.0 ? nrm / len : vec3(0.0), agreement));
    nodeChild[n] = (a.w << kOpacityShift) | packFacing(nrm, agreement);  // a leaf has no child tile
}

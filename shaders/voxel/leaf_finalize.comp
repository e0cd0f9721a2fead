// Leaf values, part 2: sums to averages with integer rounding (the same bits every build), and the
// leaf's opacity (its average coverage) into its child word.
#define SVOGI_NEED_RANGES
#define SVOGI_NEED_VALUES
#include "build_common.glsl"
#include "accum.glsl"
layout(local_size_x = kGroupSize) in;

uint roundedMean(uint sum, uint count) { return (sum + count / 2u) / count; }

void main() {
    uint r = octree.range;
    uint i = threadIndex();
    if (i >= 8u * ranges[r].tileCount) return;
    uint n = ranges[r].firstTile * 8u + i;
    uint count = accCount[n];
    if (count == 0u) {
        nodeChild[n] = 0u;
        return;
    }
    uvec4 a = uvec4(roundedMean(accAlbedoR[n], count), roundedMean(accAlbedoG[n], count),
                    roundedMean(accAlbedoB[n], count), roundedMean(accCoverage[n], count));
    nodeAlbedo[n] = a.x | (a.y << 8) | (a.z << 16) | (a.w << 24);
    vec3 nsum = vec3(ivec3(int(accNormalX[n]), int(accNormalY[n]), int(accNormalZ[n])));
    vec3 nrm = nsum / (float(count) * float(kNormalQuant));
    float len = length(nrm);
    nodeNormal[n] = packSnorm4x8(vec4(len > 0.0 ? nrm / len : vec3(0.0), min(len, 1.0)));
    vec3 e = octree.emissive != 0u
                 ? vec3(accEmissionR[n], accEmissionG[n], accEmissionB[n]) / (float(count) * float(kEmissionQuant))
                 : vec3(0.0);
    nodeEmission[n] = packRgb9e5(e * octree.maxEmission);
    nodeChild[n] = (a.w << kOpacityShift) | packFacing(nrm, min(len, 1.0));  // a leaf has no child tile
}

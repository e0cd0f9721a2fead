// Mipmap, bottom-up one level at a time: an interior node takes the filtered values of its 8 children.
// Opacity is the mean over all 8 (empty children count as empty); albedo and normal are opacity-weighted
// means over the children that hold something. Integer arithmetic: the same bits every build.
#define SVOGI_NEED_RANGES
#define SVOGI_NEED_VALUES
#include "build_common.glsl"
layout(local_size_x = kGroupSize) in;

void main() {
    uint r = octree.batch.z;
    uint i = threadIndex();
    if (i >= 8u * ranges[r].tileCount) return;
    uint n = ranges[r].firstTile * 8u + i;
    uint tile = childTile(nodeChild[n]);
    if (tile == 0u) {
        nodeChild[n] = 0u;
        return;
    }
    uint opacitySum = 0u;
    uvec3 albedoSum = uvec3(0u);
    vec3 normalSum = vec3(0.0);
    for (uint c = 0u; c < 8u; ++c) {
        uint child = tile * 8u + c;
        uint o = nodeOpacity(nodeChild[child]);
        if (o == 0u) continue;
        uint a = nodeAlbedo[child];
        albedoSum += o * ((uvec3(a) >> uvec3(0u, 8u, 16u)) & 255u);
        normalSum += float(o) * unpackSnorm4x8(nodeNormal[child]).xyz;
        opacitySum += o;
    }
    // Rounded mean, but never 0 for a node that holds something (it would vanish from the tree).
    uint opacity = opacitySum == 0u ? 0u : max(1u, (opacitySum + 4u) / 8u);
    uvec3 albedo = opacitySum > 0u ? (albedoSum + opacitySum / 2u) / opacitySum : uvec3(0u);
    nodeAlbedo[n] = albedo.x | (albedo.y << 8) | (albedo.z << 16) | (opacity << 24);
    float len = length(normalSum);
    nodeNormal[n] = packSnorm4x8(vec4(len > 0.0 ? normalSum / len : vec3(0.0),
                                      opacitySum > 0u ? min(len / float(opacitySum), 1.0) : 0.0));
    nodeChild[n] = tile | (opacity << kOpacityShift);
}

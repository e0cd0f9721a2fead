// Mipmap, bottom-up one level at a time: an interior node takes the filtered values of its 8 children.
// Opacity is directional: along each axis, front to back through each column of two children, averaged over
// the 4 columns (empty children count as empty), with a bit per face for where along it that opacity lies.
// Albedo and normal are means over the children weighted by their opacity. The same bits every build.
// Compiled twice: SVOGI_CHILDREN_ARE_LEAVES 1 for the level above the leaves, 0 for the others (llvmpipe
// would run both kinds of child read for every child).
#ifndef SVOGI_CHILDREN_ARE_LEAVES
#error "mipmap.comp is compiled with SVOGI_CHILDREN_ARE_LEAVES (OctreeBuilder)"
#endif
#define SVOGI_NEED_RANGES
#define SVOGI_NEED_VALUES
#define SVOGI_NEED_TILEDATA
#include "build_common.glsl"
layout(local_size_x = kGroupSize) in;

void main() {
    uint r = octree.range;
    uint i = threadIndex();
    if (i >= 8u * ranges[r].tileCount) return;
    uint n = ranges[r].firstTile * 8u + i;
    uint tile = childTile(nodeChild[n]);
    if (tile == 0u) {
        nodeChild[n] = 0u;
        return;
    }
    // Children one level down; leaves carry one (isotropic) opacity, interior nodes three.
    uvec3 o[8];
    for (uint c = 0u; c < 8u; ++c) {
        uint child = tile * 8u + c;
        uint word = nodeChild[child];
#if SVOGI_CHILDREN_ARE_LEAVES  // a leaf's low bits hold its facing, not a tile
        o[c] = leafAxisOpacity(word >> kOpacityShift, nodeNormal[child]);
#else
        uint childTileIndex = childTile(word);
        o[c] = childTileIndex == 0u ? uvec3(word >> kOpacityShift)
                                    : unpackOpacity3(tileData[childTileIndex * kTileDataWords + kTileOpacityWord]);
#endif
    }
    // Along each axis: front-to-back through the two children of each of the 4 columns, then their mean.
    vec3 dirOpacity = vec3(0.0);
    for (uint c = 0u; c < 8u; ++c) {
        for (uint axis = 0u; axis < 3u; ++axis) {
            uint bit = 1u << axis;
            if ((c & bit) != 0u) continue;  // visit each column once, from its near child
            float a0 = float(o[c][axis]) / 255.0, a1 = float(o[c | bit][axis]) / 255.0;
            dirOpacity[axis] += 1.0 - (1.0 - a0) * (1.0 - a1);
        }
    }
    uvec3 dq = uvec3(dirOpacity / 4.0 * 255.0 + 0.5);
    uint opacitySum = 0u;
    uvec3 albedoSum = uvec3(0u);
    vec3 normalSum = vec3(0.0);
    for (uint c = 0u; c < 8u; ++c) {
        uint child = tile * 8u + c;
        uint w = nodeOpacity(nodeChild[child]);
        if (w == 0u) continue;
        uint a = nodeAlbedo[child];
        albedoSum += w * ((uvec3(a) >> uvec3(0u, 8u, 16u)) & 255u);
        normalSum += float(w) * unpackSnorm4x8(nodeNormal[child]).xyz;
        opacitySum += w;
    }
    // Never 0 for a node that holds something (it would vanish from the tree).
    if (opacitySum > 0u) dq = max(dq, uvec3(1u));
    // Per face, whether the layer of children a ray travelling that way meets first holds most of its alpha
    // (shared/interop.h, kNearLayerShift).
    uint nearBits = 0u;
    for (uint face = 0u; face < 6u; ++face) {
        uint axis = face / 2u, bit = 1u << axis;
        bool positive = (face & 1u) == 0u;
        uint nearSum = 0u;
        for (uint c = 0u; c < 8u; ++c)
            if (((c & bit) == 0u) == positive) nearSum += o[c][axis];
        if (dq[axis] > 0u && 100u * nearSum >= 4u * kNearLayerPercent * dq[axis]) nearBits |= 1u << face;
    }
    uint opacity = (dq.x + dq.y + dq.z + 1u) / 3u;
    uvec3 albedo = opacitySum > 0u ? exactDiv(albedoSum + opacitySum / 2u, opacitySum) : uvec3(0u);
    nodeAlbedo[n] = albedo.x | (albedo.y << 8) | (albedo.z << 16) | (opacity << 24);
    float len = length(normalSum);
    nodeNormal[n] = packSnorm4x8(vec4(len > 0.0 ? normalSum / len : vec3(0.0),
                                      opacitySum > 0u ? min(len / float(opacitySum), 1.0) : 0.0));
    tileData[tile * kTileDataWords + kTileOpacityWord] =
        dq.x | (dq.y << 8) | (dq.z << 16) | (nearBits << kNearLayerShift);
    nodeChild[n] = tile | (opacity << kOpacityShift);
}

// The top map (shared/interop.h): a thread per position of levels 0 .. topMapLevel finds its node by a descent
// from the root and writes the node's child tile, or, where the way ends in a node without children (the
// position's own node included), kTopMapEmpty | that node's level. Run once the tree's nodes are final, after
// every build.
#include "octree.glsl"
#include "dispatch.glsl"
layout(std430, binding = kSsboTopMap) writeonly buffer TopMapBlock { uint topMap[]; };
layout(local_size_x = kGroupSize) in;

void main() {
    uint i = threadIndex();
    uint k = octree.topMapLevel;
    if (i >= topMapOffset(k + 1u)) return;
    uint level = 0u;
    while (level < k && i >= topMapOffset(level + 1u)) ++level;
    uint local = i - topMapOffset(level);
    uint mask = (1u << level) - 1u;
    uvec3 q = uvec3(local & mask, (local >> level) & mask, local >> (2u * level));
    uint node = 0u;
    for (uint l = 1u; l <= level; ++l) {
        uint tile = childTile(nodeChild[node]);
        if (tile == 0u) {
            topMap[i] = kTopMapEmpty | (l - 1u);
            return;
        }
        node = tile * 8u + octantOf(q >> (level - l));
    }
    uint tile = childTile(nodeChild[node]);
    topMap[i] = tile == 0u ? (kTopMapEmpty | level) : tile;
}

// Tag: one thread per fragment steps one level down from the node it reached at the previous level and
// flags the node it lands in for subdivision.
#define SVOGI_NEED_COUNTERS
#define SVOGI_NEED_FRAGMENTS
#include "build_common.glsl"
layout(local_size_x = kGroupSize) in;

void main() {
    uint i = threadIndex();
    if (i >= fragmentsInList()) return;
    uint level = octree.level;
    uint node = 0u;
    if (level > 0u) {
        uint parent = fragNode[i];
        if (parent == kInvalidNode) return;
        uint tile = childTile(nodeChild[parent]);
        if (tile == 0u || tile >= counters.tileCapacity) {  // pool overflow: the build is redone
            fragNode[i] = kInvalidNode;
            return;
        }
        uvec3 p = fragmentPos(i) >> (octree.levels - level);
        node = tile * 8u + octantOf(p);
    }
    fragNode[i] = node;
    // Near the root thousands of fragments share a node: look before taking the atomic.
    if ((nodeChild[node] & kNodeFlag) == 0u) atomicOr(nodeChild[node], kNodeFlag);
}

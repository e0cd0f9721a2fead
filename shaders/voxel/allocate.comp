// Allocate: one thread per node of a level range; a flagged node without children gets a tile of 8 from
// the pool's atomic counter, and the tile records the node's position.
#define SVOGI_NEED_COUNTERS
#define SVOGI_NEED_TILEPOS
#define SVOGI_NEED_RANGES
#include "build_common.glsl"
layout(local_size_x = kGroupSize) in;

void main() {
    uint r = octree.range;
    uint i = threadIndex();
    if (i >= 8u * ranges[r].tileCount) return;
    uint node = ranges[r].firstTile * 8u + i;
    uint word = nodeChild[node];
    if ((word & kNodeFlag) == 0u) return;
    uint tile = childTile(word);
    if (tile == 0u) {
        tile = atomicAdd(counters.tileCount, 1u);
        if (tile >= counters.tileCapacity) tile = 0u;  // overflow: counted, the build is redone
        else tilePos[tile] = packPos(nodePosition(node, octree.level));
    }
    nodeChild[node] = tile;
}

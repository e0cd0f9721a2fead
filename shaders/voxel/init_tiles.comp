// Initialize the tiles handed out by the last allocation: no children, empty accumulators and values.
#define SVOGI_NEED_RANGES
#define SVOGI_NEED_VALUES
#include "build_common.glsl"
#include "accum.glsl"
layout(local_size_x = kGroupSize) in;

void main() {
    uint r = octree.range;
    uint i = threadIndex();
    if (i >= 8u * ranges[r].tileCount) return;
    uint n = ranges[r].firstTile * 8u + i;
    nodeChild[n] = 0u;
    nodeAlbedo[n] = 0u;
    nodeNormal[n] = 0u;
    leafSums[n] = LeafSums(0u, 0u, 0u, 0u);
#if SVOGI_SCENE_EMITS  // else emission is not allocated (OctreeBuilder::ensureNodeCapacity)
    nodeEmission[n] = 0u;
    leafEmission[n] = LeafEmissionSums(0u, 0u, 0u, 0u);
#endif
}

// Initialize the tiles handed out by the last allocation: no children and empty values, or, at the leaf level
// (SVOGI_INIT_LEAVES 1), empty sums: leaf_finalize writes every leaf's values, and nothing reads them before.
#ifndef SVOGI_INIT_LEAVES
#error "init_tiles.comp is compiled with SVOGI_INIT_LEAVES (OctreeBuilder)"
#endif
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
#if SVOGI_INIT_LEAVES
    leafSums[n] = LeafSums(0u, 0u, 0u, 0u);
#if SVOGI_SCENE_EMITS  // else emission is not allocated (OctreeBuilder::ensureNodeCapacity)
    leafEmission[n] = LeafEmissionSums(0u, 0u, 0u, 0u);
#endif
#else
    nodeChild[n] = 0u;
    nodeAlbedo[n] = 0u;
    nodeNormal[n] = 0u;
#if SVOGI_SCENE_EMITS
    nodeEmission[n] = 0u;
#endif
#endif
}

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
    accAlbedoRG[n] = 0u; accAlbedoBA[n] = 0u; accNormalXY[n] = 0u; accCountZ[n] = 0u;
    if (SVOGI_SCENE_EMITS != 0) {  // else emission is not allocated (OctreeBuilder::ensureNodeCapacity)
        nodeEmission[n] = 0u;
        accEmissionR[n] = 0u; accEmissionG[n] = 0u; accEmissionB[n] = 0u;
    }
}

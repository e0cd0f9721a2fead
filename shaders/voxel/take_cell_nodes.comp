// Top cells, step 4: a thread per fragment takes its node at level cellLevel - 1 from the cells' map; the tags
// go on from level cellLevel.
#define SVOGI_NEED_COUNTERS
#define SVOGI_NEED_FRAGMENTS
#include "build_common.glsl"
#include "cells.glsl"
layout(std430, binding = kSsboCellNodes) readonly buffer CellNodeBlock { uint cellNodes[]; };
layout(local_size_x = kGroupSize) in;

void main() {
    uint i = threadIndex();
    if (i >= fragmentsInList()) return;
    uvec3 parent = fragmentPos(i) >> (cellShift() + 1u);
    fragNode[i] = cellNodes[cellIndex(parent, octree.cellLevel - 1u)];
}

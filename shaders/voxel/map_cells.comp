// Top cells, step 3: a thread per cell writes the node its cell's parent has at level cellLevel - 1 (every cell
// of a parent writes the same node) into the map that the fragments' first tag reads (tag.comp).
#define SVOGI_NEED_COUNTERS
#define SVOGI_NEED_FRAGMENTS
#include "build_common.glsl"
#include "cells.glsl"
layout(std430, binding = kSsboCellNodes) writeonly buffer CellNodeBlock { uint cellNodes[]; };
layout(local_size_x = kGroupSize) in;

void main() {
    uint i = threadIndex();
    if (i >= fragmentsInList()) return;
    uvec3 parent = fragmentPos(i) >> (cellShift() + 1u);
    cellNodes[cellIndex(parent, octree.cellLevel - 1u)] = fragNode[i];
}

// Top cells, step 1: a thread per fragment sets its cell's bit (see cells.glsl).
#define SVOGI_NEED_COUNTERS
#define SVOGI_NEED_FRAGMENTS
#include "build_common.glsl"
#include "cells.glsl"
layout(std430, binding = kSsboOccupancy) buffer CellBlock { uint cells[]; };
layout(local_size_x = kGroupSize) in;

void main() {
    uint i = threadIndex();
    if (i >= fragmentsInList()) return;
    uint c = cellIndex(fragmentPos(i) >> cellShift(), octree.cellLevel);
    uint bit = 1u << (c & 31u);
    // Some hundred fragments share a cell: look before taking the atomic.
    if ((cells[c >> 5] & bit) == 0u) atomicOr(cells[c >> 5], bit);
}

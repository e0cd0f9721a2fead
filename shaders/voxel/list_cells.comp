// Top cells, step 2: a thread per word of the cell grid appends its occupied cells, as fragments at the cells'
// first leaf, to the cell list (bound where the fragments are; the counter is the fragment counter).
#define SVOGI_NO_CHILD
#include "octree.glsl"
#include "cells.glsl"
layout(std430, binding = kSsboOccupancy) readonly buffer CellBlock { uint cells[]; };
layout(std430, binding = kSsboFragments) writeonly buffer CellListBlock { VoxelFragment cellList[]; };
layout(std430, binding = kSsboCounters) buffer CounterBlock { BuildCounters counters; };
#include "dispatch.glsl"
layout(local_size_x = kGroupSize) in;

void main() {
    uint w = threadIndex();
    uint level = octree.cellLevel;
    if (w >= max((1u << (3u * level)) / 32u, 1u)) return;
    uint bits = cells[w];
    if (bits == 0u) return;
    uint slot = atomicAdd(counters.fragmentCount, uint(bitCount(bits)));
    uint mask = (1u << level) - 1u;
    while (bits != 0u) {
        uint b = uint(findLSB(bits));
        bits &= bits - 1u;
        uint c = w * 32u + b;
        uvec3 leaf = uvec3(c & mask, (c >> level) & mask, c >> (2u * level)) << cellShift();
        if (slot < counters.fragmentCapacity)
            cellList[slot] = VoxelFragment(fragmentPosWord(leaf), 0u, fragmentPosHighBits(leaf), 0u);
        ++slot;
    }
}

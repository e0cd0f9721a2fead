// Tag: one thread per fragment steps one level down from the node it reached at the previous level and
// flags the node it lands in for subdivision. Compiled twice: with SVOGI_TAG_FROM_CELLS 1 for the first level
// below the top cells (OctreeBuilder::subdivideTopLevels), where the fragment starts from its cell's parent
// in the cells' map and steps down two levels (the cells tagged their own), 0 for the others.
#ifndef SVOGI_TAG_FROM_CELLS
#error "tag.comp is compiled with SVOGI_TAG_FROM_CELLS (OctreeBuilder)"
#endif
#define SVOGI_NEED_COUNTERS
#define SVOGI_NEED_FRAGMENTS
#include "build_common.glsl"
#if SVOGI_TAG_FROM_CELLS
#include "cells.glsl"
layout(std430, binding = kSsboCellNodes) readonly buffer CellNodeBlock { uint cellNodes[]; };
#endif
layout(local_size_x = kGroupSize) in;

// The node of `level` below `parent` (at level - 1) on the way to leaf position `pos`; kInvalidNode when the
// parent is (the fragment's earlier step failed) or the pool overflowed (counted: the build is redone).
uint stepDown(uint parent, uvec3 pos, uint level) {
    if (parent == kInvalidNode) return kInvalidNode;
    uint tile = childTile(nodeChild[parent]);
    if (tile == 0u || tile >= counters.tileCapacity) return kInvalidNode;
    return tile * 8u + octantOf(pos >> (octree.levels - level));
}

void main() {
    uint i = threadIndex();
    if (i >= fragmentsInList()) return;
    uint level = octree.level;
    uint node = 0u;
    if (level > 0u) {
        uvec3 pos = fragmentPos(i);
#if SVOGI_TAG_FROM_CELLS  // from the node of the cell's parent, at level cellLevel - 1 = level - 2
        uint parent = stepDown(cellNodes[cellIndex(pos >> (cellShift() + 1u), octree.cellLevel - 1u)], pos,
                               octree.cellLevel);
#else
        uint parent = fragNode[i];
#endif
        node = stepDown(parent, pos, level);
    }
    fragNode[i] = node;
    if (node == kInvalidNode) return;
    // Near the root thousands of fragments share a node: look before taking the atomic.
    if ((nodeChild[node] & kNodeFlag) == 0u) atomicOr(nodeChild[node], kNodeFlag);
}

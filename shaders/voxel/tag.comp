// Tag: one thread per fragment steps one level down from the node it reached at the previous level and
// flags the node it lands in for subdivision. Compiled twice: with SVOGI_TAG_FROM_CELLS 1 for the first level
// below the top cells (OctreeBuilder::subdivideTopLevels), where the node at the previous level comes from the
// cells' map rather than from the fragment's own record, 0 for the others.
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

void main() {
    uint i = threadIndex();
    if (i >= fragmentsInList()) return;
    uint level = octree.level;
    uint node = 0u;
    if (level > 0u) {
#if SVOGI_TAG_FROM_CELLS  // the node of the cell's parent, at level cellLevel - 1
        uint parent = cellNodes[cellIndex(fragmentPos(i) >> (cellShift() + 1u), octree.cellLevel - 1u)];
#else
        uint parent = fragNode[i];
#endif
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

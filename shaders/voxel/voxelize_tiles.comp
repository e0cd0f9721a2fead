// Compute voxelizer, step 2: a thread per work tile that step 1 cut out of a large triangle.
#define SVOGI_NO_CHILD
#include "octree.glsl"
#include "../common/material.glsl"
#include "dispatch.glsl"

#ifdef SVOGI_OCCUPANCY  // the up-front node check: a bit per voxel, no fragments
layout(std430, binding = kSsboOccupancy) buffer OccupancyBlock { uint occupancy[]; };
#else
layout(std430, binding = kSsboFragments) writeonly buffer FragmentBlock { VoxelFragment fragments[]; };
#endif
layout(std430, binding = kSsboCounters) coherent buffer CounterBlock { BuildCounters counters; };
layout(std430, binding = kSsboVoxelizeWork) readonly buffer WorkBlock { VoxelizeWork work[]; };
#include "voxelize_column.glsl"
#include "voxelize_triangle.glsl"

layout(local_size_x = kGroupSize) in;

void main() {
    uint i = threadIndex();
    if (i >= min(counters.workCount, counters.workCapacity)) return;
    VoxelizeWork w = work[i];
    VoxelTriangle T;
    if (!loadTriangle(w.triangle, T)) return;
    int side = int(kVoxelizeTileSide << (w.tile >> 24));
    ivec2 lo = T.lo + ivec2(w.tile & 4095u, (w.tile >> 12) & 4095u) * side;
    voxelizeColumns(T, lo, min(lo + side - 1, T.hi));
}

// Compute voxelizer, step 1: a thread per triangle of the batch. A triangle whose columns fit in one work tile
// is voxelized here; a larger one is cut into work tiles for step 2 (voxelize_tiles.comp).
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
layout(std430, binding = kSsboVoxelizeWork) writeonly buffer WorkBlock { VoxelizeWork work[]; };
#include "voxelize_column.glsl"
#include "voxelize_triangle.glsl"

layout(local_size_x = kGroupSize) in;
layout(location = kLocVoxelizeFirstTriangle) uniform uint uFirstTriangle;
layout(location = kLocVoxelizeTriangleCount) uniform uint uTriangleCount;

void main() {
    uint i = threadIndex();
    if (i >= uTriangleCount) return;
    uint triangle = uFirstTriangle + i;
    VoxelTriangle T;
    if (!loadTriangle(triangle, T)) return;
    ivec2 columns = T.hi - T.lo + 1;
    if (columns.x <= 0 || columns.y <= 0) return;
    if (columns.x <= int(kVoxelizeTileSide) && columns.y <= int(kVoxelizeTileSide)) {
        voxelizeColumns(T, T.lo, T.hi);
        return;
    }
    uint shift = tileShift(columns);
    int side = int(kVoxelizeTileSide << shift);
    ivec2 tiles = (columns + side - 1) / side;
    uint n = uint(tiles.x * tiles.y);
    uint first = atomicAdd(counters.workCount, n);
    if (first + n > counters.workCapacity) return;  // counted: the build grows the list and redoes the batch
    for (uint k = 0u; k < n; ++k)
        work[first + k] = VoxelizeWork(triangle, (k % uint(tiles.x)) | ((k / uint(tiles.x)) << 12) | (shift << 24));
}

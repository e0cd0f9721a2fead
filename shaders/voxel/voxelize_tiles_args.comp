// Dispatch size for one thread per work tile of the compute voxelizer.
#define SVOGI_NEED_COUNTERS
#define SVOGI_NEED_ARGS
#include "build_common.glsl"
layout(local_size_x = 1) in;
void main() { dispatchArgs[kSlotVoxelizeTiles] = argsFor(min(counters.workCount, counters.workCapacity)); }

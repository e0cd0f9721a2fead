// Book-keeping around an allocation: kRecordBefore notes the first tile that the allocation will hand out
// for (batch, level + 1); kRecordAfter notes how many it handed out and writes their dispatch and draw sizes.
#define SVOGI_NEED_COUNTERS
#define SVOGI_NEED_RANGES
#define SVOGI_NEED_ARGS
#include "build_common.glsl"
layout(local_size_x = 1) in;
layout(location = kLocRecordStep) uniform uint uStep;

void main() {
    uint r = rangeIndex(octree.batch, octree.level + 1u);
    if (uStep == kRecordBefore) {
        ranges[r].firstTile = tilesInPool();
        ranges[r].tileCount = 0u;
    } else {
        uint count = tilesInPool() - ranges[r].firstTile;
        ranges[r].tileCount = count;
        dispatchArgs[slotNodes(r)] = argsFor(8u * count);
        drawArgs[r] = DrawArgs(36u, 8u * count, 0u, 0u);
    }
}

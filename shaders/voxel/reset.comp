// Start of a build: the pool holds only the root tile; range (batch 0, level 0) is that tile. Its 8 nodes are
// then initialized by init_tiles (this pass stays under the 16 storage blocks a compute shader may use).
#define SVOGI_NEED_COUNTERS
#define SVOGI_NEED_TILEPOS
#define SVOGI_NEED_RANGES
#define SVOGI_NEED_ARGS
#include "build_common.glsl"

layout(local_size_x = 1) in;

void main() {
    counters.tileCount = 1u;
    tilePos[0] = 0u;
    ranges[0] = LevelRange(0u, 1u, 0u, 0u);
    dispatchArgs[slotNodes(0u)] = argsFor(8u);
    drawArgs[0] = DrawArgs(36u, 1u, 0u, 0u);
}

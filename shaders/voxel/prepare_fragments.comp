// Dispatch size for one thread per fragment of the current batch.
#define SVOGI_NEED_COUNTERS
#define SVOGI_NEED_ARGS
#include "build_common.glsl"
layout(local_size_x = 1) in;
void main() { dispatchArgs[kSlotFragments] = argsFor(fragmentsInList()); }

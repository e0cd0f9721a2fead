// Buffers that only the octree build touches.
#include "octree.glsl"

#ifdef SVOGI_NEED_FRAGMENTS
layout(std430, binding = kSsboFragments) readonly buffer FragmentBlock { VoxelFragment fragments[]; };
layout(std430, binding = kSsboFragNode) buffer FragNodeBlock { uint fragNode[]; };
#endif
#ifdef SVOGI_NEED_COUNTERS
layout(std430, binding = kSsboCounters) buffer CounterBlock { BuildCounters counters; };
#endif
#ifdef SVOGI_NEED_ARGS
layout(std430, binding = kSsboIndirect) buffer IndirectBlock { DispatchArgs dispatchArgs[]; };
layout(std430, binding = kSsboDrawArgs) buffer DrawArgsBlock { DrawArgs drawArgs[]; };
#endif

#include "dispatch.glsl"

DispatchArgs argsFor(uint threads) {
    uint groups = (threads + kGroupSize - 1u) / kGroupSize;
    uint x = min(groups, octree.maxGroupsX);
    uint y = x == 0u ? 0u : (groups + x - 1u) / x;
    return DispatchArgs(x, y == 0u ? 0u : y, 1u, 0u);
}

#ifdef SVOGI_NEED_COUNTERS
uint fragmentsInList() { return min(counters.fragmentCount, counters.fragmentCapacity); }
uint tilesInPool() { return min(counters.tileCount, counters.tileCapacity); }
#endif

#ifdef SVOGI_NEED_FRAGMENTS
uvec3 fragmentPos(uint i) { return fragmentPosition(fragments[i]); }
#endif

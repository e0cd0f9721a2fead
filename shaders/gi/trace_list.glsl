// The list of pixels a trace traces (gpu::TraceList, then one entry a pixel), appended to by the passes that
// pick them (gi/reproject.comp, gi/refine.comp) and dispatched indirectly: its header counts the groups.
layout(std430, binding = kSsboTraceList) buffer TraceListBlock {
    TraceList traceList;
    uint tracePixels[];
};

void appendToTrace(ivec2 pix) {
    uint i = atomicAdd(traceList.count, 1u);
    if (i % (kTraceGroupSize * kTraceGroupSize) == 0u) atomicAdd(traceList.groupsX, 1u);
    tracePixels[i] = uint(pix.x) | (uint(pix.y) << 16);
}

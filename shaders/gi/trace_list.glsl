// The list of pixels a trace traces (gpu::TraceList, then one entry a pixel), appended to by the passes that
// pick them (gi/reproject.comp, gi/refine.comp) and dispatched indirectly: its header counts the groups.
layout(std430, binding = kSsboTraceList) buffer TraceListBlock {
    TraceList traceList;
    uint tracePixels[];
};

void appendToTrace(ivec2 pix) {
    uint i = atomicAdd(traceList.count, 1u);
    uint group = i / (kTraceGroupSize * kTraceGroupSize);
    if (i % (kTraceGroupSize * kTraceGroupSize) == 0u) {  // a new group: the dispatch grows to hold it
        atomicMax(traceList.groupsX, min(group + 1u, kTraceListRowGroups));
        atomicMax(traceList.groupsY, group / kTraceListRowGroups + 1u);
    }
    tracePixels[i] = uint(pix.x) | (uint(pix.y) << 16);
}

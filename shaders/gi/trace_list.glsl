// The list of pixels a trace traces (gpu::TraceList, then one entry a pixel), appended to by the passes that
// pick them (gi/reproject.comp, gi/refine.comp) and dispatched indirectly: its header counts the groups.
layout(std430, binding = kSsboTraceList) buffer TraceListBlock {
    TraceList traceList;
    uint tracePixels[];
};

const uint kListGroupSize = kTraceGroupSize * kTraceGroupSize;
shared uint sListSlot[kListGroupSize];  // first flags per invocation, then its place among the group's
shared uint sListBase;

// Appends the pixels of a kTraceGroupSize^2 group that are `listed`, in invocation order, in one range of
// the list, and adds those that are `surface` pixels to the list's count of them: one atomic each per group,
// and the trace's SIMD vectors take neighbours. (Appended one by one, the pixels of groups that ran at once
// interleaved: 0.92-0.97x the adaptive trace on llvmpipe, docs/performance.md.) Every invocation of the
// group calls it, in uniform control flow.
void listForTrace(bool listed, bool surface, ivec2 pix) {
    uint li = gl_LocalInvocationIndex;
    sListSlot[li] = (listed ? 1u : 0u) | (surface ? 0x10000u : 0u);
    barrier();
    if (li == 0u) {
        uint n = 0u, surfaces = 0u;
        for (uint k = 0u; k < kListGroupSize; ++k) {
            uint flags = sListSlot[k];
            sListSlot[k] = n;
            n += flags & 0xFFFFu;
            surfaces += flags >> 16;
        }
        if (surfaces > 0u) atomicAdd(traceList.surfaces, surfaces);
        sListBase = 0u;
        if (n > 0u) {
            sListBase = atomicAdd(traceList.count, n);
            // The dispatch grows to hold the range's last entry.
            uint groups = (sListBase + n + kListGroupSize - 1u) / kListGroupSize;
            atomicMax(traceList.groupsX, min(groups, kTraceListRowGroups));
            atomicMax(traceList.groupsY, (groups - 1u) / kTraceListRowGroups + 1u);
        }
    }
    barrier();
    if (listed) tracePixels[sListBase + sListSlot[li]] = uint(pix.x) | (uint(pix.y) << 16);
}

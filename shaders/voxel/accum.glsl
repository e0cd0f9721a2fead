// The leaf sums and the spill table: integer sums over a leaf's fragments (see shared/interop.h).
// SVOGI_SCENE_EMITS (OctreeBuilder) says whether the emission sums exist; compiled in, since llvmpipe runs
// both sides of a branch on a uniform.
#ifndef SVOGI_SCENE_EMITS
#error "the build is compiled with SVOGI_SCENE_EMITS (OctreeBuilder)"
#endif
layout(std430, binding = kSsboLeafSums) buffer LeafSumBlock { LeafSums leafSums[]; };
#if SVOGI_SCENE_EMITS
layout(std430, binding = kSsboLeafEmissionSums) buffer LeafEmissionBlock { LeafEmissionSums leafEmission[]; };
#endif

#ifdef SVOGI_NEED_SPILL  // with SVOGI_NEED_COUNTERS (the table's capacity)
layout(std430, binding = kSsboLeafSpill) buffer SpillBlock { LeafSpill spill[]; };

// The leaf's spill entry: found, or (with `insert`) taken; kNoSpill when the probes run out (counted, so
// that the build grows the table and is redone) or, without `insert`, when the leaf has none.
uint spillSlot(uint leaf, bool insert) {
    uint mask = counters.spillCapacity - 1u;
    uint h = (leaf * 2654435761u) & mask;  // Knuth's multiplicative hash
    for (uint k = 0u; k < kSpillProbes; ++k) {
        uint s = (h + k) & mask;
        uint key = insert ? atomicCompSwap(spill[s].leaf, 0u, leaf + 1u) : spill[s].leaf;
        if (key == leaf + 1u) return s;
        if (key == 0u) {
            if (!insert) return kNoSpill;
            atomicAdd(counters.spillCount, 1u);
            return s;
        }
    }
    if (insert) atomicAdd(counters.spillMisses, 1u);
    return kNoSpill;
}
#endif

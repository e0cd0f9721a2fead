// The pixel of invocation `li` in its group: eight consecutive invocations (a SIMD vector of 8 lanes on
// llvmpipe, which runs both sides of every branch its lanes disagree on) trace a 2 x 4 block of pixels, whose
// cones march more alike than a row of 8: 0.91x the trace on Sponza, 0.96x on cornell-sun (docs/performance.md).
// Blocks fill the kTraceGroupSize^2 group row by row; the same pixels as gl_GlobalInvocationID, in another order.
// The refine and the reprojection take their pixels in the same order, so that the pixels they list for the
// trace come in blocks too (0.95x the adaptive trace on Sponza).
ivec2 groupPixel(uint li) {
    uint block = li >> 3, blocksPerRow = kTraceGroupSize / 2u;
    uvec2 inGroup = uvec2((li & 1u) + 2u * (block % blocksPerRow), ((li >> 1) & 3u) + 4u * (block / blocksPerRow));
    return ivec2(gl_WorkGroupID.xy * kTraceGroupSize + inGroup);
}

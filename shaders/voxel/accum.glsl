// The leaf accumulator planes: integer sums over a leaf's fragments (see shared/interop.h).
layout(std430, binding = kSsboAccumBase + 0u) buffer Acc0 { uint accAlbedoR[]; };
layout(std430, binding = kSsboAccumBase + 1u) buffer Acc1 { uint accAlbedoG[]; };
layout(std430, binding = kSsboAccumBase + 2u) buffer Acc2 { uint accAlbedoB[]; };
layout(std430, binding = kSsboAccumBase + 3u) buffer Acc3 { uint accCoverage[]; };
layout(std430, binding = kSsboAccumBase + 4u) buffer Acc4 { uint accNormalX[]; };
layout(std430, binding = kSsboAccumBase + 5u) buffer Acc5 { uint accNormalY[]; };
layout(std430, binding = kSsboAccumBase + 6u) buffer Acc6 { uint accNormalZ[]; };
layout(std430, binding = kSsboAccumBase + 7u) buffer Acc7 { uint accEmissionR[]; };
layout(std430, binding = kSsboAccumBase + 8u) buffer Acc8 { uint accEmissionG[]; };
layout(std430, binding = kSsboAccumBase + 9u) buffer Acc9 { uint accEmissionB[]; };
layout(std430, binding = kSsboAccumBase + 10u) buffer Acc10 { uint accCount[]; };

// The leaf accumulator planes: integer sums over a leaf's fragments (see shared/interop.h).
layout(std430, binding = kSsboAccumBase + kAccumAlbedoR) buffer Acc0 { uint accAlbedoR[]; };
layout(std430, binding = kSsboAccumBase + kAccumAlbedoG) buffer Acc1 { uint accAlbedoG[]; };
layout(std430, binding = kSsboAccumBase + kAccumAlbedoB) buffer Acc2 { uint accAlbedoB[]; };
layout(std430, binding = kSsboAccumBase + kAccumCoverage) buffer Acc3 { uint accCoverage[]; };
layout(std430, binding = kSsboAccumBase + kAccumNormalX) buffer Acc4 { uint accNormalX[]; };
layout(std430, binding = kSsboAccumBase + kAccumNormalY) buffer Acc5 { uint accNormalY[]; };
layout(std430, binding = kSsboAccumBase + kAccumNormalZ) buffer Acc6 { uint accNormalZ[]; };
layout(std430, binding = kSsboAccumBase + kAccumEmissionR) buffer Acc7 { uint accEmissionR[]; };
layout(std430, binding = kSsboAccumBase + kAccumEmissionG) buffer Acc8 { uint accEmissionG[]; };
layout(std430, binding = kSsboAccumBase + kAccumEmissionB) buffer Acc9 { uint accEmissionB[]; };
layout(std430, binding = kSsboAccumBase + kAccumCount) buffer Acc10 { uint accCount[]; };

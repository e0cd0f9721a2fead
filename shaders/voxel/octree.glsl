// Octree storage shared by the build, light injection, tracing and debug passes (layouts: shared/interop.h).
#include "../shared/interop.h"

layout(std140, binding = kUboPass) uniform OctreeBlock { OctreeParams octree; };

// Storage blocks are declared only where used (define SVOGI_NEED_* before including): Mesa counts every
// declared block against the 16 a compute shader may have.
#ifndef SVOGI_NO_CHILD
layout(std430, binding = kSsboNodeChild) buffer ChildBlock { uint nodeChild[]; };
#endif
#ifdef SVOGI_NEED_TILEPOS
layout(std430, binding = kSsboTilePos) buffer TilePosBlock { uint tilePos[]; };
#endif
#ifdef SVOGI_NEED_RANGES
layout(std430, binding = kSsboLevelInfo) buffer LevelBlock { LevelRange ranges[]; };
#endif
#ifdef SVOGI_NEED_VALUES
layout(std430, binding = kSsboNodeAlbedo) buffer AlbedoBlock { uint nodeAlbedo[]; };
layout(std430, binding = kSsboNodeNormal) buffer NormalBlock { uint nodeNormal[]; };
layout(std430, binding = kSsboNodeEmission) buffer EmissionBlock { uint nodeEmission[]; };
#endif

uint childTile(uint word) { return word & kTileMask; }
uint nodeOpacity(uint word) { return word >> kOpacityShift; }

uvec3 unpackPos(uint p) { return uvec3(p & 1023u, (p >> 10) & 1023u, p >> 20); }
uint packPos(uvec3 p) { return p.x | (p.y << 10) | (p.z << 20); }
uvec3 octantOffset(uint i) { return uvec3(i & 1u, (i >> 1) & 1u, i >> 2); }
uint octantOf(uvec3 p) { return (p.x & 1u) | ((p.y & 1u) << 1) | ((p.z & 1u) << 2); }

#ifdef SVOGI_NEED_TILEPOS
// Level-local position of a node at `level` (its tile stores the parent's position).
uvec3 nodePosition(uint node, uint level) {
    if (level == 0u) return uvec3(0u);
    return 2u * unpackPos(tilePos[node >> 3]) + octantOffset(node & 7u);
}
#endif

uint rangeIndex(uint batch, uint level) { return batch * kMaxLevels + level; }

// Shared-exponent RGB (9 bits of mantissa each, 5-bit exponent), the node emission/radiance format.
uint packRgb9e5(vec3 rgb) {
    const float maxVal = 65408.0;  // (2^9 - 1) / 2^9 * 2^(31 - 15)
    vec3 c = clamp(rgb, 0.0, maxVal);
    float m = max(c.r, max(c.g, c.b));
    if (m < 1e-9) return 0u;
    int e = max(-16, int(floor(log2(m)))) + 1;
    float scale = exp2(float(e - 9));
    if (floor(m / scale + 0.5) >= 512.0) { e += 1; scale *= 2.0; }
    uvec3 q = uvec3(floor(c / scale + 0.5));
    return q.r | (q.g << 9) | (q.b << 18) | (uint(e + 15) << 27);
}

vec3 unpackRgb9e5(uint v) {
    int e = int(v >> 27) - 15 - 9;
    return vec3(float(v & 511u), float((v >> 9) & 511u), float((v >> 18) & 511u)) * exp2(float(e));
}

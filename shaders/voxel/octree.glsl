// Octree storage shared by the build, light injection, tracing and debug passes (layouts: shared/interop.h).
#include "../shared/interop.h"
#include "../common/exact_div.glsl"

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
#ifdef SVOGI_NEED_TILEDATA
layout(std430, binding = kSsboTileData) buffer TileDataBlock { uint tileData[]; };
#endif
#ifdef SVOGI_NEED_VALUES
layout(std430, binding = kSsboNodeAlbedo) buffer AlbedoBlock { uint nodeAlbedo[]; };
layout(std430, binding = kSsboNodeNormal) buffer NormalBlock { uint nodeNormal[]; };
layout(std430, binding = kSsboNodeEmission) buffer EmissionBlock { uint nodeEmission[]; };
#endif

uint childTile(uint word) { return word & kTileMask; }
uint nodeOpacity(uint word) { return word >> kOpacityShift; }

// Directional opacity (0..255 per axis) of an interior node from its tile record's opacity word.
uvec3 unpackOpacity3(uint w) { return uvec3(w & 255u, (w >> 8) & 255u, (w >> 16) & 255u); }

// A leaf's facing in its child word's low 24 bits, octahedral.
#include "../common/octahedral.glsl"
uint packFacing(vec3 normal, float agreement) {
    if (dot(normal, normal) <= 0.0) return 0u;
    uvec2 q = uvec2(clamp((octEncode(normalize(normal)) * 0.5 + 0.5) * 255.0 + 0.5, 0.0, 255.0));
    return q.x | (q.y << 8) | (uint(clamp(agreement, 0.0, 1.0) * 255.0 + 0.5) << 16);
}
// A leaf's mean normal and how far its fragments' normals agree (0..1), from its child word.
vec3 leafNormal(uint word) {
    return octDecode(vec2(float(word & 255u), float((word >> 8) & 255u)) / 255.0 * 2.0 - 1.0);
}
float leafAgreement(uint word) { return float((word >> 16) & 255u) / 255.0; }
// How much of a leaf's radiance a ray travelling along `dir` sees (1 from the front, 0 from behind).
float leafFacing(uint word, vec3 dir) {
    float k = leafAgreement(word);
    if (k <= 0.0) return 1.0;
    return mix(1.0, smoothstep(-0.2, 0.2, -dot(leafNormal(word), dir)), k);
}

// A leaf's opacity along each axis (0..255): its coverage times the share of an axis column that its surface
// blocks, |n_axis| / max|n| for a plane through the voxel, so that a surface seen edge-on blocks (and shows)
// nothing; blended towards isotropic as its stored agreement (snorm w) falls, which the leaf model set
// (storedLeafAgreement). Integer arithmetic, so that the CPU reference computes the same bits.
uvec3 leafAxisOpacity(uint opacity, uint packedNormal) {
    ivec4 q = ivec4(uvec4(packedNormal << 24, packedNormal << 16, packedNormal << 8, packedNormal)) >> 24;
    uvec3 m = uvec3(abs(q.xyz));
    uint top = max(m.x, max(m.y, m.z));
    if (top == 0u) return uvec3(opacity);
    uvec3 share = exactDiv(m * 255u, top);
    uint agreement = uint(clamp(q.w, 0, 127));
    uvec3 p = 255u - ((255u - share) * agreement + 63u) / 127u;
    return (opacity * p + 127u) / 255u;
}

// The opacity along `dir` of a node with these axis opacities: the largest of them, each scaled by how steeply
// the ray crosses that axis' slabs (|dir_axis| / max |dir|). A ray meets a wall it crosses whatever its angle,
// and one that runs along a floor does not (sample.glsl, interiorSampleOfTile, says why).
float crossingOpacity(vec3 axisOpacity, vec3 dir) {
    vec3 ad = abs(dir);
    vec3 crossing = axisOpacity * ad / max(ad.x, max(ad.y, ad.z));
    return max(crossing.x, max(crossing.y, crossing.z));
}
// A leaf's opacity (0..1) along `dir`, from its child word: the axis opacities of leafAxisOpacity, in floats
// from the word's facing (the tracer does not read the node normals that leafAxisOpacity takes), seen as an
// interior node's are. A ray that runs along a surface passes its voxels; a leaf whose normals disagree is the
// same from every side.
float leafOpacityAlong(uint word, vec3 dir) {
    vec3 m = abs(leafNormal(word));
    float top = max(m.x, max(m.y, m.z));
    vec3 share = top > 0.0 ? m / top : vec3(1.0);
    vec3 axis = 1.0 - (1.0 - share) * leafAgreement(word);
    return float(nodeOpacity(word)) / 255.0 * crossingOpacity(axis, dir);
}

uvec3 octantOffset(uint i) { return uvec3(i & 1u, (i >> 1) & 1u, i >> 2); }
uint octantOf(uvec3 p) { return (p.x & 1u) | ((p.y & 1u) << 1) | ((p.z & 1u) << 2); }

#ifdef SVOGI_NEED_TILEPOS
// Level-local position of a node at `level` (its tile stores the parent's position).
uvec3 nodePosition(uint node, uint level) {
    if (level == 0u) return uvec3(0u);
    return 2u * unpackPos(tilePos[node >> 3]) + octantOffset(node & 7u);
}
#endif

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
    int e = int(v >> 27) - 15 - 9;  // -24 .. 7
    // 2^e built from its bits: the same value, but llvmpipe computes exp2 with a polynomial for the fraction
    // even where there is none (4 % of the trace, which decodes three of these per interior node).
    float scale = uintBitsToFloat(uint(e + 127) << 23);
    return vec3(float(v & 511u), float((v >> 9) & 511u), float((v >> 18) & 511u)) * scale;
}

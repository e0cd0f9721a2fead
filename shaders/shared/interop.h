// Buffer layouts, binding points and bit fields shared by C++ and GLSL.
// Included by C++ (engine/) and by shaders (through the loader's #include). Keep to the common subset of both
// languages: no bool in GPU structs, vec4-aligned members in UBOs (std140) and SSBOs (std430).
#ifndef SVOGI_INTEROP_H
#define SVOGI_INTEROP_H

#ifdef __cplusplus
#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
namespace svogi::gpu {
using uint = std::uint32_t;
using vec3 = glm::vec3;
using vec4 = glm::vec4;
using uvec4 = glm::uvec4;
using ivec4 = glm::ivec4;
using mat4 = glm::mat4;
using uvec3 = glm::uvec3;
#define SVOGI_CONST(type, name, value) inline constexpr type name = value
#define SVOGI_FN constexpr  // a helper written once in the common subset of C++ and GLSL
#else
#define SVOGI_CONST(type, name, value) const type name = value
#define SVOGI_FN
#endif

// ---- binding points ------------------------------------------------------------------------------------
SVOGI_CONST(uint, kUboFrame, 0u);
SVOGI_CONST(uint, kUboPass, 1u);
SVOGI_CONST(uint, kUboPassExtra, 2u);  // a pass's own parameters where kUboPass holds the octree's

SVOGI_CONST(uint, kSsboMaterials, 0u);
SVOGI_CONST(uint, kSsboLights, 1u);
SVOGI_CONST(uint, kSsboFragments, 2u);
SVOGI_CONST(uint, kSsboCounters, 3u);
SVOGI_CONST(uint, kSsboNodeChild, 4u);
SVOGI_CONST(uint, kSsboNodeRadiance, 5u);
SVOGI_CONST(uint, kSsboSceneVertices, 6u);  // the scene's vertex buffer read as words (compute voxelizer)
SVOGI_CONST(uint, kSsboLevelInfo, 7u);
SVOGI_CONST(uint, kSsboIndirect, 8u);
SVOGI_CONST(uint, kSsboNodeAlbedo, 10u);
SVOGI_CONST(uint, kSsboNodeNormal, 11u);
SVOGI_CONST(uint, kSsboSceneIndices, 9u);  // its index buffer (32-bit indices)

SVOGI_CONST(uint, kTexBaseColorArray, 0u);  // sRGB layers: base colour, emissive
SVOGI_CONST(uint, kTexLinearArray, 1u);     // linear layers: normal, metallic-roughness
SVOGI_CONST(uint, kTexShadowMap, 2u);
SVOGI_CONST(uint, kTexGbufAlbedo, 3u);
SVOGI_CONST(uint, kTexGbufNormal, 4u);
SVOGI_CONST(uint, kTexGbufMaterial, 5u);
SVOGI_CONST(uint, kTexGbufEmission, 6u);
SVOGI_CONST(uint, kTexGbufDepth, 7u);
SVOGI_CONST(uint, kTexHdr, 8u);
SVOGI_CONST(uint, kTexIndirect, 9u);
SVOGI_CONST(uint, kTexIndirectSpecular, 11u);

// ---- uniform locations (plain uniforms, set once per draw with glProgramUniform*) ----------------------
SVOGI_CONST(int, kLocViewProj, 0);  // render/scene.vert: world -> clip
// voxel/debug_boxes.vert
SVOGI_CONST(int, kLocDebugRange, 0);     // the level range drawn (boxes)
SVOGI_CONST(int, kLocDebugLevel, 1);     // its level
SVOGI_CONST(int, kLocDebugColor, 2);     // kDebugColor*
SVOGI_CONST(int, kLocDebugMode, 3);      // kDebugMode*
SVOGI_CONST(int, kLocDebugViewProj, 4);  // world -> clip
SVOGI_CONST(uint, kDebugColorAlbedo, 0u);
SVOGI_CONST(uint, kDebugColorNormal, 1u);
SVOGI_CONST(uint, kDebugColorLevel, 2u);
SVOGI_CONST(uint, kDebugColorRadiance, 3u);  // injected (leaves) or mean mipmapped radiance, linear
SVOGI_CONST(uint, kDebugModeSolid, 0u);
SVOGI_CONST(uint, kDebugModeWireframe, 1u);
SVOGI_CONST(uint, kDebugModePoints, 2u);  // the fragment list
// voxel/record_range.comp
SVOGI_CONST(int, kLocRecordStep, 0);
SVOGI_CONST(uint, kRecordBefore, 0u);  // note the first tile an allocation will hand out
SVOGI_CONST(uint, kRecordAfter, 1u);   // note how many it handed out; write their dispatch and draw sizes
// voxel/voxelize_triangles.comp: the batch's triangles
SVOGI_CONST(int, kLocVoxelizeFirstTriangle, 0);
SVOGI_CONST(int, kLocVoxelizeTriangleCount, 1);

// ---- the scene's vertex buffer, as the compute voxelizer reads it (scene::Vertex, 13 words) ------------
SVOGI_CONST(uint, kVertexWords, 13u);
SVOGI_CONST(uint, kVertexPositionWord, 0u);   // xyz, world
SVOGI_CONST(uint, kVertexNormalWord, 3u);     // xyz, world
SVOGI_CONST(uint, kVertexUvWord, 10u);        // uv
SVOGI_CONST(uint, kVertexMaterialWord, 12u);  // uint material index
SVOGI_CONST(uint, kVertexTangentWord, 6u);    // xyz, w handedness

// ---- the scene's animation posed on the GPU (resources/ScenePose, shaders/scene/pose.comp) ----------------
// Bound only while it runs; the scene's vertex buffer at kSsboSceneVertices is what it writes.
SVOGI_CONST(uint, kSsboPoseLocal, 0u);       // the animated meshes' vertices in their nodes' (bind) space
SVOGI_CONST(uint, kSsboPoseVertexMesh, 1u);  // per local vertex: its mesh (PoseMesh index)
SVOGI_CONST(uint, kSsboPoseMeshes, 2u);      // PoseMesh per animated mesh
SVOGI_CONST(uint, kSsboPoseMorph, 3u);     // morph deltas: position, normal (vec4 each) per target and vertex
SVOGI_CONST(uint, kSsboPoseSkin, 4u);      // PoseSkinVertex per skinned vertex
SVOGI_CONST(uint, kSsboPoseMatrices, 5u);  // this frame's: a node's world, or a skin's joint matrices
SVOGI_CONST(uint, kSsboPoseWeights, 7u);   // this frame's morph weights, per mesh
SVOGI_CONST(int, kLocPoseVertexCount, 0);
struct PoseMesh {
    uint first;       // its first vertex in the scene's vertex buffer
    uint localFirst;  // and in kSsboPoseLocal
    uint count;
    uint morphFirst;  // target j's deltas of vertex k at morphFirst + j * count + k
    uint morphTargets;
    uint skinned;  // 0/1: the vertex's joints (kSsboPoseSkin at skinFirst + k) pick its matrices
    uint skinFirst;
    uint matrix;       // kSsboPoseMatrices: its node's world, or its skin's first joint matrix
    uint weightFirst;  // kSsboPoseWeights: its morphTargets weights
    uint _pad0, _pad1, _pad2;
};
struct PoseSkinVertex {
    uvec4 joints;  // indices into the skin's joints
    vec4 weights;  // normalized
};

// ---- materials -----------------------------------------------------------------------------------------
SVOGI_CONST(uint, kAlphaOpaque, 0u);
SVOGI_CONST(uint, kAlphaMask, 1u);
SVOGI_CONST(uint, kAlphaBlend, 2u);  // drawn as opaque: the deferred renderer has no transparency

SVOGI_CONST(uint, kWrapRepeat, 0u);
SVOGI_CONST(uint, kWrapClamp, 1u);
SVOGI_CONST(uint, kWrapMirror, 2u);

// Texture slots inside GpuMaterial.layers / wrap bit fields (2 bits S, 2 bits T per slot).
SVOGI_CONST(uint, kSlotBaseColor, 0u);
SVOGI_CONST(uint, kSlotMetallicRoughness, 1u);
SVOGI_CONST(uint, kSlotNormal, 2u);
SVOGI_CONST(uint, kSlotEmissive, 3u);

struct GpuMaterial {
    vec4 baseColorFactor;  // linear RGBA
    vec3 emissive;         // emissiveFactor * emissiveStrength (radiance)
    float alphaCutoff;     // kAlphaMask: alpha below it is cut out
    float metallic;
    float roughness;
    float normalScale;
    uint alphaMode;     // kAlpha*
    ivec4 layers;       // texture array layer per slot (kSlot*), -1 when absent
    uint doubleSided;   // 0/1
    uint wrapBits;      // 4 bits per slot (kSlot*): 2 bits S, 2 bits T (kWrap*)
    uint _pad0, _pad1;  // std430 rounds the struct to 16 bytes
};

// ---- lights --------------------------------------------------------------------------------------------
SVOGI_CONST(uint, kLightDirectional, 0u);
SVOGI_CONST(uint, kLightPoint, 1u);
SVOGI_CONST(uint, kLightSpot, 2u);

struct GpuLight {
    vec3 position;             // world position
    float range;               // 0 = infinite
    vec3 direction;            // the way the light travels
    uint type;                 // kLight*
    vec3 radiant;              // colour * intensity (lux for directional, candela for point and spot)
    float spotScale;           // KHR_lights_punctual's light-angle scale
    float spotOffset;          // and offset
    uint _pad0, _pad1, _pad2;  // std430 rounds the struct to 16 bytes
};

// ---- views: compiled into the lighting and tone-map shaders as SVOGI_VIEW --------------------------
// Ids only (macros, since #if compares them); names, tone mapping and overlays are in engine/frame/View.cpp.
#define SVOGI_VIEW_FINAL 0
#define SVOGI_VIEW_ALBEDO 1
#define SVOGI_VIEW_NORMAL 2
#define SVOGI_VIEW_DEPTH 3
#define SVOGI_VIEW_DIRECT_DIFFUSE 4
#define SVOGI_VIEW_INDIRECT_DIFFUSE 5
#define SVOGI_VIEW_INDIRECT_SPECULAR 6
#define SVOGI_VIEW_AO 7
#define SVOGI_VIEW_VOXELS 8
#define SVOGI_VIEW_FRAGMENTS 9
#define SVOGI_VIEW_COUNT 10

// ---- per-frame constants -------------------------------------------------------------------------------
struct FrameUniforms {
    mat4 view;
    mat4 proj;
    mat4 viewProj;
    mat4 invViewProj;
    mat4 sunShadow;            // world -> shadow map clip space
    vec3 cameraPos;            // the eye, world
    uint punctualLightCount;   // point + spot lights in kSsboLights
    vec3 sunDirection;         // the way sunlight travels (unit)
    uint sunEnabled;           // 0/1
    vec3 sunIlluminance;       // illuminance E * colour (lux)
    float shadowTexelWorld;    // one shadow-map texel in world units
    float shadowPcfRadius;     // PCF kernel radius, texels
    float shadowNormalOffset;  // receiver offset along the normal, texels
    float shadowDepthBias;     // shadow-map depth units
    uint _pad0;                // std140 rounds the struct to 16 bytes
};

// ---- per-pass parameters (UBO kUboPass; a pass that also reads the octree has its own at kUboPassExtra) -
struct LightingParams {
    vec3 skyRadiance;        // background radiance (final view)
    uint indirectEnabled;    // 0/1: the indirect textures hold the GI pass's light
    float diffuseStrength;   // indirect diffuse multiplier
    float specularStrength;  // indirect specular multiplier
    float aoStrength;        // how much AO darkens the indirect terms, 0..1
    uint _pad0;              // std140 rounds the struct to 16 bytes
};

SVOGI_CONST(uint, kToneNone, 0u);
SVOGI_CONST(uint, kToneReinhard, 1u);
SVOGI_CONST(uint, kToneAces, 2u);

struct ToneMapParams {
    float exposure;     // multiplier (2^EV)
    uint toneOperator;  // kTone*
    float depthScale;   // depth view shows s / (s + d), metres
    uint _pad0;         // std140 rounds the struct to 16 bytes
};

// ---- sparse voxel octree ------------------------------------------------------------------------------
// Nodes live in tiles of 8 siblings (octant i at node 8 * tile + i). Tile 0 holds the root at node 0 (its
// other 7 slots stay empty), so tile index 0 also means "no children".
// Child word of a node: bits 0..23 child tile; during the build bit 31 flags "subdivide"; once built,
// bits 24..31 hold the node's opacity (0..255): a leaf's coverage, an interior node's mean directional
// opacity. Leaves have no children, so their bits 0..23 hold the surface's facing instead: its normal
// (octahedral, 8 + 8 bits) and how strongly the leaf's fragments agree on it (8 bits). A leaf is seen lit
// from the front and dark from behind in proportion to that agreement.
//
// Interior nodes are anisotropic (Crassin et al. 2011): opacity along each axis and radiance along each of
// the 6 axis directions are pre-integrated front to back through the node's children, so a wall stays opaque
// seen face-on at every level and a wall lit on one side stays dark seen from the other. That data belongs to
// the interior node, but it is stored in a per-tile record indexed by the node's child tile (kSsboTileData,
// kTileDataWords words per tile): only interior nodes have a tile, so leaves pay nothing for it.
SVOGI_CONST(uint, kMaxLevels, 12u);   // levels 0 (root) .. 11 (2048^3 leaves)
SVOGI_CONST(uint, kMaxBatches, 16u);  // triangle batches per build when the fragment list cannot hold all
SVOGI_CONST(uint, kTileMask, 0x00FFFFFFu);
SVOGI_CONST(uint, kNodeFlag, 0x80000000u);
SVOGI_CONST(uint, kOpacityShift, 24u);
SVOGI_CONST(uint, kGroupSize, 64u);  // compute work-group width of every octree pass
SVOGI_CONST(uint, kInvalidNode, 0xFFFFFFFFu);

// Level ranges: the tiles one batch added at one level, indexed batch-major.
SVOGI_CONST(uint, kMaxRanges, kMaxBatches* kMaxLevels);
SVOGI_FN uint rangeIndex(uint batch, uint level) {
    return batch * kMaxLevels + level;
}
// Indirect dispatch slots: slot 0 a thread per fragment, slot 1 + r a thread per node of range r, the last a
// thread per work tile of the compute voxelizer.
SVOGI_CONST(uint, kSlotFragments, 0u);
SVOGI_FN uint slotNodes(uint range) {
    return 1u + range;
}
SVOGI_CONST(uint, kSlotVoxelizeTiles, 1u + kMaxRanges);
SVOGI_CONST(uint, kDispatchSlots, 2u + kMaxRanges);

// A tile's position (its parent node's, level-local): 10 bits per axis, so levels up to 10 below the tile.
SVOGI_CONST(uint, kPosBits, 10u);
SVOGI_CONST(uint, kPosMask, 1023u);
SVOGI_FN uint packPos(uvec3 p) {
    return p.x | (p.y << kPosBits) | (p.z << (2u * kPosBits));
}
SVOGI_FN uvec3 unpackPos(uint p) {
    return uvec3(p & kPosMask, (p >> kPosBits) & kPosMask, p >> (2u * kPosBits));
}

// Leaf sums (a LeafSums record per node, indexed like the pool): sums over a leaf's fragments. Integer sums
// make the leaf average independent of the order in which threads add (docs/design-notes.md, determinism).
// The 8-bit values (albedo, coverage, and the normal biased by kNormalBias to 1..255) are summed two to a
// word, 16 bits each, over a leaf's first kPackedSumFragments fragments (257 x 255 < 2^16: no carry crosses a
// half); the count, which shares a word with the normal's z, says which fragments those were, and the rest of
// a crowded leaf's fragments take their addition to that word back and add full sums to its entry in the
// spill table (LeafSpill; leaf_accumulate.comp says why the count stays exact). One record of four words, so
// that a fragment's four atomics touch one cache line rather than four planes. Emission (10 bits per channel)
// has its own records, only in a scene that emits.
struct LeafSums {
    uint albedoRG;  // r | g << 16
    uint albedoBA;  // b | coverage << 16
    uint normalXY;  // (x + bias) | (y + bias) << 16
    uint countZ;    // (z + bias) | count << 16, over the first kPackedSumFragments
};
struct LeafEmissionSums {
    uint r, g, b;
    uint _pad0;  // std430 rounds the struct to 16 bytes
};
SVOGI_CONST(uint, kPackedSumFragments, 257u);
SVOGI_CONST(uint, kNormalBias, 128u);
SVOGI_CONST(uint, kSsboLeafSums, 12u);          // LeafSums per node
SVOGI_CONST(uint, kSsboLeafEmissionSums, 13u);  // LeafEmissionSums per node (a scene that emits)
SVOGI_CONST(uint, kSsboLeafSpill, 20u);  // LeafSpill entries: an open-addressing hash on the leaf's node
SVOGI_CONST(uint, kSpillProbes, 32u);    // slots a lookup tries before it counts a miss (the table grows)
SVOGI_CONST(uint, kNoSpill, 0xFFFFFFFFu);
// The sums of a leaf's fragments past its first kPackedSumFragments.
struct LeafSpill {
    uint leaf;  // the leaf's node + 1; 0: a free slot
    uint count;
    uint albedoR, albedoG, albedoB, coverage;
    uint normalX, normalY, normalZ;  // signed, two's complement
};
SVOGI_CONST(uint, kSsboTilePos, 23u);
SVOGI_CONST(uint, kSsboFragNode, 24u);
SVOGI_CONST(uint, kSsboNodeEmission, 25u);
SVOGI_CONST(uint, kSsboDrawArgs, 26u);
SVOGI_CONST(uint, kSsboTileData, 27u);
SVOGI_CONST(uint, kSsboTraceCounts, 28u);   // svogi bench --count: the trace's cost counters
SVOGI_CONST(uint, kSsboVoxelizeWork, 29u);  // the compute voxelizer's work tiles (VoxelizeWork)
SVOGI_CONST(uint, kSsboTraceList, 30u);     // the pixels a spread or adaptive trace traces (TraceList)
SVOGI_CONST(uint, kSsboOccupancy, 31u);  // a bit per voxel of a coarser grid: the node check, the top cells
SVOGI_CONST(uint, kSsboCellNodes, 21u);  // the top cells' parents' nodes, a word per cell of cellLevel - 1
SVOGI_CONST(uint, kMaxCellLevel, 7u);    // 128^3 cells: a 256 KB grid, a 1 MB node map
// Tile record: words 0..5 RGB9E5 radiance seen travelling along +x, -x, +y, -y, +z, -z; word 6 the opacity
// along x | y << 8 | z << 16 (the same both ways along an axis), and from bit kNearLayerShift a bit per face
// (in the words' order): set where the layer of 4 children that a ray travelling that way meets first gives
// at least kNearLayerPercent % of the node's alpha along that axis (their mean opacity against the quantized
// column mean), i.e. what the face shows lies mostly in the node's entry half. Integer, so that the CPU twin
// sets the same bits. The tracer's entry-side test (GiSettings::entrySide, SVOGI_ENTRY_SIDE) reads them.
SVOGI_CONST(uint, kTileDataWords, 7u);
SVOGI_CONST(uint, kTileOpacityWord, 6u);
SVOGI_CONST(uint, kNearLayerShift, 24u);
SVOGI_CONST(uint, kNearLayerPercent, 50u);
SVOGI_CONST(uint, kNearLayerMask, 63u);

// The top map (kSsboTopMap): the child tile of the node at every position of levels 0 .. topMapLevel, dense,
// level after level (level l from topMapOffset(l) on, position x + y 2^l + z 4^l). A look-up reads one word
// there and descends only the levels below topMapLevel, instead of every level from the root: a cone step's
// 64 look-ups were half of the trace (docs/performance.md). The tile, not the node: an interior node at these
// levels is sampled from its tile record alone, and the node one level below is tile * 8 + octant, so every
// look-up reads one word fewer. Where a position's node has no children, or there is no node (an ancestor
// has no children), the word is kTopMapEmpty | the deepest level on its way that has a node. Built after the
// tree, read by the tracer.
SVOGI_CONST(uint, kSsboTopMap, 22u);
SVOGI_CONST(uint, kMaxTopMapLevel, 6u);  // 64^3 positions at the deepest: 1.1 MB over the levels
SVOGI_CONST(uint, kTopMapEmpty, 0x80000000u);
SVOGI_CONST(uint, kTopMapReachedMask, 0xFFu);
// Two levels above the leaves, at most kMaxTopMapLevel: the descents below it are what the tracer unrolls.
SVOGI_FN uint topMapLevel(uint levels) {
    uint k = levels > 2u ? levels - 2u : 0u;
    return k < kMaxTopMapLevel ? k : kMaxTopMapLevel;
}
SVOGI_FN uint topMapOffset(uint level) {
    return ((1u << (3u * level)) - 1u) / 7u;
}
SVOGI_FN uint topMapEntries(uint levels) {
    return topMapOffset(topMapLevel(levels) + 1u);
}
// The most levels any tree has below its map: the steps shaders/gi/sample.glsl writes out.
SVOGI_CONST(uint, kMaxDescentSteps, 5u);

SVOGI_CONST(uint, kNormalQuant, 127u);  // fragment normal components as signed 8-bit
// Leaves and the directions they face (OctreeParams::leafModel). A leaf's facing and axis opacities blend
// towards isotropic as its agreement falls: blended, the agreement is its fragments' (the length of their
// mean normal, 0..1). Planar: a leaf that does not emit and whose normals agree at least kPlanarAgreement
// stores agreement 1, the plane of its mean normal; below it (a thin two-sided sheet in one voxel) and on
// emitters the blend stays. A box's edge voxel (two faces at right angles: agreement 0.71) is two planes, not
// a rough surface: blended, it shows its sunlit outside through the wall in coarse nodes, though only one of
// its faces is lit. An emitter's faces all emit, so there the blend's wider facing is the closer one
// (docs/quality.md has the models on the room suite).
SVOGI_CONST(uint, kLeafModelBlended, 0u);
SVOGI_CONST(uint, kLeafModelPlanar, 1u);
SVOGI_CONST(float, kPlanarAgreement, 0.25);
// How much of a leaf its fragments cover (its opacity, 0..255), from the sum of their coverage, their count
// and their agreement (the length of their mean normal). A surface cut into several triangles inside one
// voxel gives a fragment per triangle, each with its own share, so the sum is the surface's coverage and the
// mean is a fraction of it: with the mean, the same room cut into 256 times the triangles lost a third of its
// indirect light (docs/quality.md). Fragments of different surfaces (a box's edge, two at right angles:
// agreement 0.71; a corner, three: 0.58) each cover the voxel along their own axis, so the sum is divided by
// how many surfaces the agreement says there are, 1 / agreement^2 (exact for equal numbers of fragments per
// surface), and never by more than the count (a thin sheet's two faces, whose normals cancel, keep the mean).
SVOGI_FN uint leafCoverage(uint coverageSum, uint count, float agreement) {
    float a2 = agreement * agreement;
    float surfaces = a2 * float(count) > 1.0f ? 1.0f / a2 : float(count);
    float c = float(coverageSum) / (surfaces < 1.0f ? 1.0f : surfaces) + 0.5f;
    return c >= 255.0f ? 255u : uint(c);
}
SVOGI_FN float storedLeafAgreement(float agreement, uint leafModel, bool emits) {
    return leafModel == kLeafModelPlanar && !emits && agreement >= kPlanarAgreement ? 1.0f : agreement;
}
SVOGI_CONST(uint, kEmissionQuant, 1023u);  // fragment emission as 10 bits per channel of the scene maximum

// One voxel fragment (16 bytes): produced by voxelization, read by the build. Its leaf coordinates take 11
// bits per axis (2048 per side): z's eleventh bit rides in the normal's unused top byte.
struct VoxelFragment {
    uint pos;       // x | y << 11 | (z & 1023) << 22
    uint albedo;    // RGBA8: linear albedo, a = coverage (alpha x the share of the voxel the triangle covers)
    uint normal;    // x, y, z as signed 8-bit (kNormalQuant); the top byte z >> 10
    uint emission;  // r | g << 10 | b << 20 in units of maxEmission / kEmissionQuant
};
SVOGI_FN uint fragmentPosWord(uvec3 v) {
    return v.x | (v.y << 11u) | ((v.z & 1023u) << 22u);
}
SVOGI_FN uint fragmentPosHighBits(uvec3 v) {  // in the normal's top byte
    return (v.z >> 10u) << 24u;
}
SVOGI_FN uvec3 fragmentPosition(VoxelFragment f) {
    return uvec3(f.pos & 2047u, (f.pos >> 11) & 2047u, (f.pos >> 22) | ((f.normal >> 24) << 10));
}

struct BuildCounters {
    uint fragmentCount;  // fragments appended (may exceed capacity: then the batch is redone)
    uint fragmentCapacity;
    uint tileCount;  // tiles handed out (may exceed capacity: then the build is redone)
    uint tileCapacity;
    uint batch;      // current batch
    uint workCount;  // compute voxelizer: work tiles appended (may exceed capacity: the batch is redone)
    uint workCapacity;
    uint spillCount;     // leaves that took a spill entry
    uint spillCapacity;  // entries (a power of two)
    uint spillMisses;    // fragments that found no free entry within kSpillProbes: the build is redone
    uint pad0, pad1;
};

// The compute voxelizer: a thread per triangle voxelizes the columns of its projected bounds when they fit in
// one work tile (kVoxelizeTileSide^2 columns of the dominant axis' plane) and otherwise appends one work
// tile per kVoxelizeTileSide^2 block of them, voxelized by a thread each, so that one floor triangle does not
// serialize a thread (and stays far inside llvmpipe's loop budget).
// A triangle that would need more than kVoxelizeMaxTiles tiles uses tiles twice as wide per step (the tile's
// shift), so that neither the writing thread nor a tile's thread runs long.
SVOGI_CONST(uint, kVoxelizeTileSide, 4u);
SVOGI_CONST(uint, kVoxelizeMaxTiles, 16384u);
struct VoxelizeWork {
    uint triangle;  // index of the triangle (first index / 3)
    uint tile;  // x | y << 12 | shift << 24: the tile's place among the triangle's tiles of side 4 << shift
};

SVOGI_CONST(uint, kVoxelizerCompute, 1u);  // voxel/voxelize_*.comp: exact, a thread per triangle or tile
SVOGI_CONST(uint, kVoxelizerRaster,
            2u);  // voxel/voxelize.{vert,geom,frag}: one draw, conservative rasterization

struct LevelRange {
    uint firstTile;
    uint tileCount;
    uint pad0, pad1;
};

struct DispatchArgs {  // glDispatchComputeIndirect, padded to 16 bytes
    uint x, y, z, pad;
};

struct DrawArgs {  // glDrawArraysIndirect
    uint count, instanceCount, first, baseInstance;
};

// The voxelization modes. The voxelizer's programs are compiled per mode (SVOGI_VOXELIZE_THIN 0/1) and per
// scene (SVOGI_SCENE_EMITS 0/1: some material emits), as are the build's leaf programs (SVOGI_SCENE_EMITS):
// OctreeBuilder::voxelizerDefines.
SVOGI_CONST(uint, kVoxelizeThin, 0u);          // the voxels the rasterizer's pixel centres hit
SVOGI_CONST(uint, kVoxelizeConservative, 1u);  // every voxel a triangle touches

struct OctreeParams {
    vec3 origin;        // world position of the cube's min corner
    float side;         // the cube's side, world units
    uint resolution;    // leaves per side, 2^levels
    uint levels;        // L: leaves at level L, the root at 0
    uint alphaTest;     // 0/1: cut out alpha-masked materials while voxelizing
    float maxEmission;  // largest emitted radiance in the scene (the fragments' emission scale)
    uint batch;         // the triangle batch of this dispatch
    uint level;         // the level this dispatch works on
    uint range;         // rangeIndex(batch, level) of the nodes it walks
    uint maxGroupsX;    // work groups per dimension (larger dispatches wrap into y)
    uint emissive;      // 0/1: some material emits (else the emission sums are not allocated)
    uint cellLevel;     // the levels above it are built from the batch's occupied cells there (0: none)
    uint topMapLevel;   // the top map's deepest level (topMapLevel(levels))
    uint leafModel;     // kLeafModelBlended or kLeafModelPlanar
};

// ---- light injection and cone tracing -------------------------------------------------------------
// Leaves hold their outgoing radiance (RGB9E5, kSsboNodeRadiance); interior nodes their directional radiance
// in the tile record (above).
SVOGI_CONST(uint, kMaxCones, 16u);
// Rays per diffuse cone where cones are cast as rays (GiSettings::coneRays): each ray's march counts against
// llvmpipe's loop budget (65,535 iterations an invocation, DEVELOPERS.md): 12 cones of 16 rays take 2,670
// steps a pixel on average on Sponza at 256^3 (docs/performance.md, "The cones as rays"); 32, not counted,
// about twice as many.
SVOGI_CONST(uint, kMaxConeRays, 32u);

struct InjectParams {
    uint sunShadows;        // 0/1: the sun through its shadow map (0: unshadowed)
    uint punctualShadows;   // 0/1: point and spot shadows marched through the octree
    float normalOffset;     // shadow lookup offset off the voxel centre, leaf voxels
    uint enclosedEmitters;  // 0/1: an emitting leaf inside a closed object emits nothing (inject.comp)
    uint facesMean;         // 0/1: a leaf of several faces gets their mean irradiance (inject.comp)
};

// Cone footprint per march step.
SVOGI_CONST(uint, kFootprintNarrow, 0u);  // one sample on the axis
SVOGI_CONST(uint, kFootprintWide, 1u);    // four across the cross-section once the cone is wide

SVOGI_CONST(uint, kTraceGroupSize, 8u);  // the trace and upsample work groups are 8 x 8 pixels

// Image units of the trace and the upsample.
SVOGI_CONST(uint, kImageDiffuseOut, 0u);   // rgb indirect diffuse, a AO
SVOGI_CONST(uint, kImageSpecularOut, 1u);  // rgb indirect specular
SVOGI_CONST(uint, kImageDiffuseIn, 2u);    // the half-resolution trace (upsample), a coarser grid (refine)
SVOGI_CONST(uint, kImageSpecularIn, 3u);
SVOGI_CONST(uint, kImageSurfaceOut, 4u);  // spread trace: the surface each traced pixel holds light for
SVOGI_CONST(uint, kImageSurfaceIn, 5u);   // the same of the previous frame (rgba32ui: position, normal)
SVOGI_CONST(uint, kImageUnits, 6u);

// The trace spread over frames (GiSettings::spreadFrames, `svogi view` on a software renderer): each frame
// traces the traced pixels of one phase of a 2x2 pattern and those whose history does not hold their
// surface; the others take the last frame's light at their surface's place in it (gi/reproject.comp).
SVOGI_CONST(uint, kMaxSpreadFrames, 4u);
// The list the reprojection or the refine writes and the trace reads, dispatched indirectly: groups of
// kTraceGroupSize^2 list entries, each entry a pixel (x | y << 16). The groups are laid out in rows of
// kTraceListRowGroups, so that no dispatch exceeds the 65,535 groups along an axis that GL promises (an
// 8192^2 image lists up to a million groups).
SVOGI_CONST(uint, kTraceListRowGroups, 32768u);
struct TraceList {
    uint groupsX;   // min(groups, kTraceListRowGroups), groups = ceil(count / kTraceGroupSize^2): counted
                    // as entries are appended
    uint groupsY;   // ceil(groups / kTraceListRowGroups)
    uint groupsZ;   // 1
    uint count;     // entries in `pixels`, which follows the header in the buffer
    uint surfaces;  // traced pixels that see a surface (not the sky): what a frame traced whole traces
                    // (the adaptive trace: counted on the image's grid only)
    uint _pad0, _pad1, _pad2;
};
struct ReprojectParams {
    mat4 previousViewProj;  // the previous frame's camera
    uint spreadFrames;      // 2..kMaxSpreadFrames
    uint phase;             // which pixels of the pattern are due this frame: frame index % spreadFrames
    uint historyValid;      // 0: the previous frame left nothing to reuse (every pixel is traced)
    uint pixelScale;        // G-buffer pixels per traced pixel along each axis
    uint fillHoles;  // 0/1: pixels the history cannot give are filled from traced neighbours, not traced
    uint _pad0, _pad1, _pad2;
};
// The specular alpha a hole carries from gi/reproject.comp through gi/fill_holes.comp (else 1; the sky 0).
SVOGI_CONST(float, kHoleMarker, -1.0);

// The adaptive trace (GiSettings::sampling): a grid of every 2^levels-th pixel is traced, then each finer
// grid takes the mean of its coarse neighbours where they agree and traces the rest (gi/refine.comp, which
// appends to the TraceList above). Neighbours agree when each lies on the pixel's surface and their light
// is within the tolerance of their mean.
SVOGI_CONST(uint, kMaxAdaptiveLevels, 3u);
SVOGI_CONST(float, kRefineNormalCos, 0.95);  // normals within 18 degrees of the pixel's
SVOGI_CONST(float, kRefinePlaneSlope, 0.2);  // the pixel within 0.2 x its distance to them of their plane
SVOGI_CONST(float, kRefineRoughness, 0.1);   // roughness (the specular cone's aperture) within 0.1
struct RefineParams {
    uint fineScale;  // G-buffer pixels per pixel of the grid refined to (the coarse grid has twice as many)
    uint modulate;   // 0/1: the finest grid, whose light takes its albedo and Fresnel (the trace's own)
    float
        tolerance;  // neighbours' light within this fraction of their mean (L1 over rgb, diffuse + specular)
    uint _pad0;
};

// Hardware-independent cost of the trace (svogi bench --count; the trace compiled with SVOGI_COUNT): 64-bit
// sums (lo, hi words) over the traced pixels, per slot.
SVOGI_CONST(uint, kCountSlotPixels, 0u);  // pixels traced (surfaces; the sky traces nothing)
SVOGI_CONST(uint, kCountSteps, 0u);       // march steps of the cones (and near-field probe samples)
SVOGI_CONST(uint, kCountDescents, 1u);    // node look-ups, each a descent from the root
SVOGI_CONST(uint, kCountLevels, 2u);      // levels those descents went down (dependent reads)
SVOGI_CONST(uint, kCountWords, 3u);       // 32-bit words read from the octree's buffers
SVOGI_CONST(uint, kCountFetches, 4u);     // texture fetches (the G-buffer; the octree is in buffers)
SVOGI_CONST(uint, kCountSamples, 5u);  // quadrilinear samples (8 nodes looked up, two levels): 1 or 4 a step
SVOGI_CONST(uint, kCountKinds, 6u);
SVOGI_CONST(uint, kCountSlotDiffuse, 1u);                 // slots 1 .. kCountKinds: the diffuse cones
SVOGI_CONST(uint, kCountSlotSpecular, 1u + kCountKinds);  // then the specular cone
SVOGI_CONST(uint, kCountSlots, 1u + 2u * kCountKinds);

// One pixel's cones, recorded (svogi render --probe X,Y; the trace compiled with SVOGI_PROBE): what each cone
// gathered and how its march went, to study the tracer where an image is wrong.
SVOGI_CONST(uint, kSsboTraceProbe, 14u);
SVOGI_CONST(uint, kProbeNone, 0xFFFFFFFFu);  // ConeParams::probeX when no pixel is probed
struct ProbeCone {
    vec4 direction;  // xyz: the cone's axis (world), w: its weight (diffuse: cosine-weighted share, sum pi)
    vec4 radiance;   // rgb: the radiance it gathered, a: its opacity at the end
    vec4 march;      // x: opacity the near-field probes gave, y: distance to the nearest wall its axis
                     // (with the quadrant walls: its quadrants' rays) met (0: none), z: march steps,
                     // w: opacity the wall fill added (the quadrants' mean)
};
// One march step of the cone whose steps a probe records (svogi render --probe-steps N,
// ConeParams::probeCone), after the step's samples were composited.
SVOGI_CONST(uint, kProbeSteps, 32u);  // the steps recorded, the first ones (the march takes up to 256)
struct ProbeStep {
    vec4 where;  // x: distance along the axis (world), y: level sampled (continuous, 0 root .. leaves),
                 // z: the cone's diameter there (world), w: the quadrants still gathering (bit q: quadrant q)
    vec4 opacity;  // each quadrant's opacity so far (without the quadrant walls: x alone)
    vec4 light;    // each quadrant's light so far, premultiplied (the mean of its r, g and b)
};
struct ProbeRecord {
    uvec4 header;   // x: 1 once written, y: diffuse cones, z: 1 with a specular cone, w: unused
    vec4 albedo;    // the surface's albedo (rgb), a: the cone aperture (radians)
    vec4 light;     // what the trace stored: indirect diffuse (rgb, albedo applied) and AO
    vec4 specular;  // indirect specular (rgb), a: the specular cone's aperture (radians)
    ProbeCone cones[kMaxCones + 1u];  // the diffuse cones, then the specular one
    // The recorded cone (ConeParams::probeCone): x: its index (kProbeNone: none), y: the steps it marched,
    // z: its quadrants (4 with the quadrant walls, else 1), w: unused
    uvec4 stepHeader;
    vec4 quadrantWalls;  // each quadrant's wall distance (world; 0: none met)
    vec4 quadrantFill;   // the opacity each quadrant took from the wall fill
    ProbeStep steps[kProbeSteps];
};

struct ConeParams {
    uint coneCount;             // diffuse cones in `cones`
    float aperture;             // diffuse cone aperture, radians
    float maxDistance;          // how far cones march, world
    float stepFactor;           // march step as a fraction of the cone diameter
    float startOffset;          // cone origin off the surface, leaf voxels
    float aoDistance;           // distance over which AO gathers opacity, world
    float minSpecularAperture;  // narrowest specular cone, radians
    uint specular;              // 0/1: trace the specular cone
    uint stopAtWall;            // 0/1: end each cone just past the first wall its axis meets
    float wallTransmittance;    // transmittance along the axis that counts as a wall
    float wallMargin;           // how far past the hit a cone still gathers, x the hit's distance
    uint pixelScale;            // G-buffer pixels per traced pixel along each axis (1 full, 2 half)
    uint footprint;             // kFootprint*
    uint nearField;             // 0/1: probe the first voxel from the surface point itself
    uint clipBehind;            // 0/1: weigh nodes by their share in front of the receiver's plane
    uint pixelList;             // 0/1: trace the pixels of kSsboTraceList (spread, adaptive), not the grid
    uint wallFill;              // 0/1: a walled cone fills what its march left open from that wall
    uint probeX, probeY;        // the traced pixel a probing trace records (SVOGI_PROBE), kProbeNone: none
    uint probeCone;             // the cone of that pixel whose steps it records (coneCount: the specular one)
    vec4 cones[kMaxCones];      // xyz direction in the normal's frame (z = normal), w weight (sum = pi)
};

#ifdef __cplusplus
static_assert(sizeof(VoxelFragment) == 16);
static_assert(sizeof(VoxelizeWork) == 8 && sizeof(BuildCounters) == 48 && sizeof(LeafSpill) == 36 &&
              sizeof(LeafSums) == 16 && sizeof(LeafEmissionSums) == 16);
// Sizes, and the offsets where std140/std430 align a vec3 or vec4 to 16 bytes.
static_assert(sizeof(OctreeParams) == 64);
static_assert(sizeof(ConeParams) == 5 * 16 + kMaxCones * 16 && offsetof(ConeParams, cones) == 80);
static_assert(sizeof(InjectParams) == 20);
static_assert(sizeof(ProbeCone) == 48 && sizeof(ProbeStep) == 48 &&
              sizeof(ProbeRecord) == 4 * 16 + (kMaxCones + 1) * 48 + 3 * 16 + kProbeSteps * 48);
static_assert(sizeof(PoseMesh) == 48 && sizeof(PoseSkinVertex) == 32);
static_assert(sizeof(TraceList) == 32 && sizeof(ReprojectParams) == 96 && sizeof(RefineParams) == 16);
static_assert(sizeof(LightingParams) == 32);
static_assert(sizeof(ToneMapParams) == 16);
static_assert(sizeof(GpuMaterial) == 80 && offsetof(GpuMaterial, emissive) == 16 &&
              offsetof(GpuMaterial, layers) == 48);
static_assert(sizeof(GpuLight) == 64 && offsetof(GpuLight, direction) == 16 &&
              offsetof(GpuLight, radiant) == 32);
static_assert(sizeof(FrameUniforms) == 5 * 64 + 4 * 16 && offsetof(FrameUniforms, sunDirection) == 336 &&
              offsetof(FrameUniforms, sunIlluminance) == 352);
}  // namespace svogi::gpu
#endif

#endif

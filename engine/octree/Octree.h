#pragma once
// Octree facts shared by the builder, the CPU reference and the tests: the grid cube, settings, statistics,
// the memory report, and a read-back of the built tree keyed by position (addresses differ between builds).
#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "scene/Scene.h"

namespace svogi::octree {

// The cube the octree covers: around the scene's bounds, slightly enlarged so no surface lies on its faces.
struct Grid {
    glm::vec3 origin{0.0f};  // min corner
    float side = 1.0f;       // world units
    int levels = 8;          // leaves at 2^levels per side
    int resolution() const { return 1 << levels; }
    float voxelSize() const { return side / static_cast<float>(resolution()); }
    static Grid around(const scene::Bounds& b, int levels);
};

struct OctreeStats {
    int levels = 0;
    std::uint64_t fragments = 0;      // appended over all batches
    std::uint64_t spilledLeaves = 0;  // leaves with more fragments than their packed sums take
    int spillGrows = 0;
    std::uint64_t topCells =
        0;  // occupied cells that built the levels above the cell level, over all batches
    int batches = 0;
    int fragmentGrows = 0, nodeGrows = 0, batchSplits = 0;  // this build's recoveries from overflow
    std::vector<std::uint64_t> nodesPerLevel;  // allocated node slots per level (level 0: the root)
    std::uint64_t nodes = 0;
    std::uint64_t fragmentCapacity = 0, nodeCapacity = 0;
    const char* voxelizer = "";       // the voxelizer that made the fragments (compute | raster)
    std::uint64_t voxelizeTiles = 0;  // compute voxelizer: work tiles cut from large triangles
    int workGrows = 0;                // compute voxelizer: work-list grows this build
    std::uint64_t topMapEntries = 0;  // words of the top map (gpu::topMapEntries), resident with the tree
    std::string lastEvent;            // human-readable note of the last grow/split, for the log and the UI
};

// The seed's memory table (MB = 2^20 bytes), for any scene and level count.
struct MemoryReport {
    double denseTexture = 0;  // res^3 x bytes per leaf payload
    double fullOctree = 0;    // (8^(L+1) - 1) / 7 nodes x bytes per node
    double fragmentList = 0;  // fragments x bytes per fragment
    double svo = 0;           // everything the tracer reads: the nodes' resident bytes and the top map
    double topMap = 0;        // of which the top map (the look-ups' index of the top levels)
    double working = 0;       // every other buffer the build holds (capacity, not use)
};

inline constexpr std::size_t kResidentBytesPerNode = 8;  // child word (with opacity) + RGB9E5 radiance
inline constexpr std::size_t kTileRecordBytes = 28;  // per interior node: 6 directional radiances + opacities
inline constexpr std::size_t kFragmentBytes = 16;  // gpu::VoxelFragment (static_assert in OctreeBuilder.cpp)

MemoryReport memoryReport(const OctreeStats& stats, std::size_t workingBytes);

// A node as read back: values in their stored encodings.
struct NodeValue {
    std::uint32_t albedo = 0;      // RGBA8, a = opacity
    std::uint32_t normal = 0;      // snorm RGBA8, a = length of the mean normal
    std::uint32_t emission = 0;    // RGB9E5 (leaves)
    std::uint32_t opacity = 0;     // 0..255: a leaf's coverage, an interior node's mean directional opacity
    std::uint32_t opacityXYZ = 0;  // interior nodes: along x | y << 8 | z << 16, near-layer bits (leaves: 0)
    bool interior = false;         // has a child tile
    bool operator==(const NodeValue&) const = default;
};

// Every node that holds something, by level and position (x | y << 21 | z << 42).
struct OctreeSnapshot {
    int levels = 0;
    std::vector<std::uint64_t> nodesPerLevel;
    std::vector<std::map<std::uint64_t, NodeValue>> nodes;
    static std::uint64_t key(glm::uvec3 p) {
        return std::uint64_t(p.x) | (std::uint64_t(p.y) << 21) | (std::uint64_t(p.z) << 42);
    }
    static glm::uvec3 position(std::uint64_t k) {
        return glm::uvec3(k & 0x1FFFFF, (k >> 21) & 0x1FFFFF, k >> 42);
    }
};

// Largest emitted radiance of any material (the fragment emission scale); 1 when nothing emits.
float maxEmission(const scene::Scene& scene);
bool emits(const scene::Scene& scene);
// The area of the scene's opaque triangles, each projected along the dominant axis of its normal (world
// units^2). Divided by a leaf voxel's face area it is a lower bound on the voxel fragments either voxelizer
// makes: a triangle touches at least as many columns of its dominant axis as its projection covers, and at
// least one voxel in each.
double projectedArea(const scene::Scene& scene);  // some material has a non-zero emission

}  // namespace svogi::octree

#pragma once
// The sparse voxel octree, rebuilt on the GPU every frame (Crassin & Green 2012), in named steps:
//   reset the tree -> for each triangle batch: voxelize it into the fragment list, subdivide each level (tag,
//   allocate, initialize), add its fragments to the leaves' sums -> index the top levels' nodes (the top
//   map) -> turn the sums into leaf values -> mipmap to the interior nodes -> statistics.
// Work sizes flow between levels through indirect dispatch; the CPU reads the fragment count after each
// batch's voxelization and the tile count at the end, to detect overflow. An overflowing fragment list grows
// (up to the storage-block limit, then the triangles are split into batches that share one tree), an
// overflowing node pool grows, and the build is redone in the same frame: nothing is dropped.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "gl/Objects.h"
#include "gl/Program.h"
#include "gl/UniformBlock.h"
#include "octree/Octree.h"
#include "platform/DispatchTimer.h"
#include "platform/Profiler.h"
#include "resources/OctreeGpu.h"
#include "resources/SceneGpu.h"
#include "settings/Field.h"
#include "shared/interop.h"

namespace svogi::voxel {

enum class VoxelizationMode : std::uint32_t {
    Thin = gpu::kVoxelizeThin,
    Conservative = gpu::kVoxelizeConservative
};

// Which voxelizer makes the fragment list. Both give the same voxels (the triangle/box overlap test with the
// same slack); auto picks the one measured faster on this kind of device (docs/performance.md).
enum class Voxelizer : std::uint32_t {
    Auto = 0,
    Compute = gpu::kVoxelizerCompute,
    Raster = gpu::kVoxelizerRaster
};
const char* voxelizerName(Voxelizer v);

// How a leaf faces (shaders/shared/interop.h kLeafModelBlended): blended towards isotropic as its fragments'
// normals disagree, or the plane of its mean normal unless they nearly cancel.
enum class LeafModel : std::uint32_t { Blended = gpu::kLeafModelBlended, Planar = gpu::kLeafModelPlanar };

// Defaults here; range, unit and help in fields().
struct OctreeSettings {
    int levels = 8;
    VoxelizationMode mode = VoxelizationMode::Conservative;
    Voxelizer voxelizer = Voxelizer::Auto;
    bool alphaTest = true;
    LeafModel leafModel = LeafModel::Blended;
    bool rebuildEveryFrame = true;
    // Pool sizes, for tests of the overflow paths (not user settings): the list and the pool start at these
    // and grow when a counter overflows; a fragment cap of 0 is the GL storage-block limit (past it,
    // batches split).
    std::size_t initialFragmentCapacity = 1u << 20;
    std::size_t initialNodeCapacity = 1u << 20;
    std::size_t initialWorkCapacity = 1u << 16;  // the compute voxelizer's work tiles
    std::size_t initialSpillCapacity = 1u
                                       << 10;  // leaves past kPackedSumFragments fragments (a power of two)
    std::size_t maxFragmentCapacity = 0;
    std::size_t maxNodeCapacity = 0;  // the node pool's cap; 0: one storage block

    static constexpr auto fields() {
        using S = OctreeSettings;
        using settings::field;
        return std::tuple{
            field<&S::levels>({.key = "levels",
                               .label = "resolution",
                               .help = "leaf voxels per side of the scene's cube",
                               .min = 5,
                               .max = gpu::kMaxLevels - 1,
                               .cli = "resolution",
                               .scale = settings::Scale::Exponent}),
            field<&S::mode>(
                {.key = "voxelization",
                 .label = "voxelization",
                 .help = "conservative: every voxel a triangle touches; thin: those its pixel centres hit",
                 .cli = "voxelization",
                 .choices = "thin|conservative"}),
            field<&S::voxelizer>(
                {.key = "voxelizer",
                 .label = "voxelizer",
                 .help = "compute: a thread per triangle or tile of a large one; raster: one draw through a "
                         "geometry shader; auto: the faster on this device (compute on software renderers)",
                 .cli = "voxelizer",
                 .choices = "auto|compute|raster"}),
            field<&S::alphaTest>({.key = "alpha_test",
                                  .label = "alpha test",
                                  .help = "cut out alpha-masked materials while voxelizing"}),
            field<&S::leafModel>(
                {.key = "leaf_model",
                 .label = "leaf model",
                 .help =
                     "blended: a leaf whose fragments' normals disagree is partly isotropic; planar: the "
                     "plane of their mean unless they nearly cancel or the leaf emits (less sunlight through "
                     "walls, sunlit rooms darker: docs/quality.md)",
                 .cli = "leaves",
                 .choices = "blended|planar"}),
            field<&S::rebuildEveryFrame>({.key = "rebuild_every_frame",
                                          .label = "rebuild every frame",
                                          .help = "off freezes the octree at the last build"}),
        };
    }
};

// The profiler stages of a rebuild, in order (the bench's `rebuild` is their sum).
inline constexpr const char* kStageVoxelize = "voxelize";
inline constexpr const char* kStageBuild = "build";  // tag / allocate / init of every level
inline constexpr const char* kStageLeaves = "leaves";
inline constexpr const char* kStageMipmap = "mipmap";
inline constexpr std::array<const char*, 4> kRebuildStages = {kStageVoxelize, kStageBuild, kStageLeaves,
                                                              kStageMipmap};

// One part of the build's working set (bytes allocated, not used).
struct WorkingPart {
    const char* name;
    std::size_t bytes;
};

// The up-front node check (OctreeBuilder::refuseIfNodesCannotFit): the voxels the scene's opaque triangles
// occupy at a coarser level bound the tree's nodes from below.
struct NodeCheck {
    int levels = 0;              // the tree it was made for
    int coarseLevel = 0;         // the grid it voxelized: 2^coarseLevel per side
    std::uint64_t occupied = 0;  // voxels occupied there
    std::uint64_t nodesAtLeast = 0;
    std::size_t maxNodes = 0;  // what the pool may hold
    bool alphaTest = true;
};

class OctreeBuilder {
  public:
    // `softwareRenderer` decides what the auto voxelizer means (platform::ContextInfo).
    OctreeBuilder(gl::ProgramRegistry& programs, const scene::Scene& scene, bool softwareRenderer = true);
    ~OctreeBuilder();
    OctreeBuilder(const OctreeBuilder&) = delete;
    OctreeBuilder& operator=(const OctreeBuilder&) = delete;

    OctreeSettings settings;

    // Builds when the settings ask for it (every frame, or once after a change while frozen).
    void update(const res::SceneGpu& scene, platform::Profiler& profiler);
    void build(const res::SceneGpu& scene, platform::Profiler& profiler);

    // The built tree as the passes that read it see it.
    const res::OctreeGpu& tree() const { return tree_; }
    const octree::Grid& grid() const { return grid_; }
    const octree::OctreeStats& stats() const { return stats_; }
    octree::MemoryReport memory() const;
    std::size_t workingBytes() const;
    std::vector<WorkingPart> workingSet() const;  // workingBytes() by part
    bool built() const { return tree_.built; }
    Voxelizer voxelizerInUse() const;  // the settings' voxelizer, auto resolved
    void drawUi();

    // For tests and tools (synchronous read-backs).
    octree::OctreeSnapshot readBack() const;
    std::vector<gpu::VoxelFragment> readFragments() const;  // the last batch's list
    std::vector<std::uint32_t> readTopMap() const;          // gpu::topMapEntries words
    std::uint32_t readFragmentCount() const;                // fragments in the list (the last batch)
    const std::optional<NodeCheck>& nodeCheck() const { return nodeCheck_; }  // the last one run
    // Per-program times of the last build's dispatches, when enabled (svogi bench --dispatch-times).
    platform::DispatchTimer& dispatchTimer() { return dispatchTimer_; }

  private:
    std::array<gl::Program*, 20> ownPrograms();  // the programs made at construction (the registry's)
    // The defines the voxelizer's programs are compiled with: the mode and whether the scene emits (both
    // compiled in: voxel/voxelize_column.glsl says why).
    static std::vector<std::string> voxelizerDefines(VoxelizationMode mode, bool emits);
    void compileVoxelizers(VoxelizationMode mode);
    std::size_t maxFragmentCapacity() const;  // the setting's cap, or what one storage block holds
    std::size_t maxNodeCapacity() const;
    void ensureFragmentCapacity(std::size_t fragments);
    void ensureNodeCapacity(std::size_t nodes);
    void setParams(std::uint32_t batch, std::uint32_t level, std::uint32_t range);
    void dispatch(gl::Program& p, std::uint32_t slot);
    void dispatchOne(gl::Program& p);
    void dispatchLevel(gl::Program& p, std::uint32_t level);  // every batch's range of `level`
    std::uint32_t readCounter(std::size_t offset) const;
    void bindBuild();
    void publishTree();

    // The steps of one build attempt (buildOnce); each is one profiler stage or part of one.
    bool buildOnce(const res::SceneGpu& scene, platform::Profiler& profiler);
    void resetTree();
    std::uint32_t voxelizeBatch(const res::SceneGpu& scene, std::uint32_t batch);
    void rasterizeBatch(const res::SceneGpu& scene, std::uint32_t batch);
    gpu::BuildCounters computeVoxelize(const res::SceneGpu& scene, const res::DrawRange& range,
                                       std::uint32_t batch, gl::Program& triangles, gl::Program& tiles);
    void resetVoxelizeCounters();
    void refuseIfNodesCannotFit(const res::SceneGpu& scene);
    void ensureWorkCapacity(std::size_t tiles);
    void refuseIfFragmentsCannotFit(std::size_t maxFragments) const;
    void growOrSplitFragments(std::size_t batch, std::uint32_t needed);
    void subdivideLevel(std::uint32_t batch, std::uint32_t level, gl::Program& tag);
    std::uint32_t subdivideTopLevels(std::uint32_t batch, std::uint32_t fragments);
    void ensureCellCapacity(std::size_t cells);
    void accumulateLeaves(std::uint32_t batch);
    bool growNodePoolIfFull(const gpu::BuildCounters& c);
    bool growSpillIfFull(const gpu::BuildCounters& c);
    void ensureSpillCapacity(std::size_t entries);
    void writeTopMap();
    void finalizeLeaves();
    void mipmap();
    void collectStatistics();

    gl::ProgramRegistry& registry_;
    float maxEmission_ = 1.0f;
    bool emissive_ = false;  // compiled into the voxelizer and the leaf programs (SVOGI_SCENE_EMITS)
    VoxelizationMode voxelizerMode_ = VoxelizationMode::Conservative;  // what voxelize*_ are compiled for
    gl::Program voxelize_, voxelizeTriangles_, voxelizeTiles_, voxelizeTileArgs_, reset_, prepare_, record_,
        tag_, allocate_, initTiles_, initLeafTiles_, leafAccumulate_, leafFinalize_, mipmap_,
        mipmapLeafParents_, markCells_, listCells_, mapCells_, tagFromCells_, topMap_;
    double projectedArea_ = 0.0;  // octree::projectedArea of the scene
    bool softwareRenderer_ = true;
    std::size_t maxBlockBytes_ = 0;
    std::uint32_t maxGroupsX_ = 65535;

    gl::UniformBlock<gpu::OctreeParams> params_;
    gpu::OctreeParams paramValues_{};
    gl::Framebuffer voxelFbo_;
    int voxelFboSize_ = 0;
    gl::Buffer fragments_, fragNode_, counters_, ranges_, dispatch_, drawArgs_;
    gl::Buffer work_;  // the compute voxelizer's work tiles
    std::size_t workCapacity_ = 0;
    gl::Buffer child_, tilePos_, albedo_, normal_, emission_;
    gl::Buffer radiance_;      // resident with child_: leaf radiance from light injection
    gl::Buffer tileData_;      // resident: interior nodes' directional opacity and radiance, per child tile
    gl::Buffer topMapBuffer_;  // resident: the top levels' nodes by position (shared/interop.h)
    gl::Buffer leafSums_, leafEmissionSums_;  // LeafSums, LeafEmissionSums per node
    gl::Buffer spill_;                        // LeafSpill entries
    // The top levels' cells (subdivideTopLevels): the grid's bits, the list and its nodes, the parents'
    // nodes.
    gl::Buffer cellGrid_, cellList_, cellListNode_, cellNodes_;
    std::size_t cellCapacity_ = 0;
    std::uint32_t cellGridLevel_ = 0;
    std::size_t spillCapacity_ = 0;
    std::size_t fragmentCapacity_ = 0, nodeCapacity_ = 0;
    std::vector<res::DrawRange> batches_;
    std::uint32_t lastBatchFragments_ = 0;
    // The compute voxelizer's occupancy variant, compiled when the node check first runs.
    std::unique_ptr<gl::Program> occupancyTriangles_, occupancyTiles_;
    std::optional<NodeCheck> nodeCheck_;
    platform::DispatchTimer dispatchTimer_;

    octree::Grid grid_;
    octree::OctreeStats stats_;
    res::OctreeGpu tree_;
    OctreeSettings builtWith_;
};

}  // namespace svogi::voxel

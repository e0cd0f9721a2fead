#pragma once
// The sparse voxel octree, rebuilt on the GPU every frame (Crassin & Green 2012):
//   voxelize (one draw of the scene into a fragment list) -> per level: tag, allocate, initialize ->
//   leaf values (integer sums, then means) -> mipmap to the interior nodes.
// Work sizes flow between levels through indirect dispatch; the CPU reads two counters per build (the
// fragment count after voxelizing, the tile count at the end) to detect overflow. An overflowing fragment
// list grows (up to the storage-block limit, then the triangles are split into batches that share one tree),
// an overflowing node pool grows, and the build is redone in the same frame: nothing is dropped.
#include <array>
#include <cstdint>
#include <vector>

#include "gl/Objects.h"
#include "gl/Program.h"
#include "gl/UniformBlock.h"
#include "platform/Profiler.h"
#include "render/SceneGpu.h"
#include "shared/interop.h"
#include "voxel/Octree.h"

namespace svogi::voxel {

class OctreeBuilder {
  public:
    OctreeBuilder(gl::ProgramRegistry& programs, const scene::Scene& scene);
    ~OctreeBuilder();
    OctreeBuilder(const OctreeBuilder&) = delete;
    OctreeBuilder& operator=(const OctreeBuilder&) = delete;

    OctreeSettings settings;

    // Builds when the settings ask for it (every frame, or once after a change while frozen).
    void update(const render::SceneGpu& scene, platform::Profiler& profiler);
    void build(const render::SceneGpu& scene, platform::Profiler& profiler);

    // Binds the tree for the passes that read it: params UBO, child words, tile positions, ranges, values.
    void bindForReading() const;
    const Grid& grid() const { return grid_; }
    const OctreeStats& stats() const { return stats_; }
    MemoryReport memory() const;
    std::size_t workingBytes() const;
    bool built() const { return built_; }
    void drawUi();

    // For tests and tools (synchronous read-backs).
    OctreeSnapshot readBack() const;
    std::vector<gpu::VoxelFragment> readFragments() const;  // the last batch's list
    std::uint32_t readFragmentCount() const;                // fragments in the list (the last batch)
    void bindFragments() const { fragments_.bindBase(GL_SHADER_STORAGE_BUFFER, gpu::kSsboFragments); }

    // The draw-argument buffer (one glDrawArraysIndirect record per level range) for debug views.
    const gl::Buffer& drawArgs() const { return drawArgs_; }

    // Runs `program` once per level range of `level` (one per batch), a thread per node, with the params UBO
    // naming the range. For passes that walk the tree level by level (light injection, radiance mipmap).
    void dispatchLevel(gl::Program& program, std::uint32_t level);

  private:
    std::size_t maxFragmentCapacity() const;  // the setting's cap, or what one storage block holds
    std::size_t maxNodeCapacity() const;
    void ensureFragmentCapacity(std::size_t fragments);
    void ensureNodeCapacity(std::size_t nodes);
    void setParams(std::uint32_t batch, std::uint32_t level, std::uint32_t range);
    void dispatch(gl::Program& p, std::uint32_t slot);
    void dispatchOne(gl::Program& p);
    std::uint32_t readCounter(std::size_t offset) const;
    bool buildOnce(const render::SceneGpu& scene, platform::Profiler& profiler);

    gl::ProgramRegistry& registry_;
    gl::Program voxelize_, reset_, prepare_, record_, tag_, allocate_, initTiles_, leafAccumulate_,
        leafFinalize_, mipmap_;
    float maxEmission_ = 1.0f;
    std::size_t maxBlockBytes_ = 0;
    std::uint32_t maxGroupsX_ = 65535;

    gl::UniformBlock<gpu::OctreeParams> params_;
    gpu::OctreeParams paramValues_{};
    gl::Framebuffer voxelFbo_;
    int voxelFboSize_ = 0;
    gl::Buffer fragments_, fragNode_, counters_, ranges_, dispatch_, drawArgs_;
    gl::Buffer child_, tilePos_, albedo_, normal_, emission_;
    gl::Buffer radiance_;  // resident with child_: leaf radiance from light injection
    gl::Buffer tileData_;  // resident: interior nodes' directional opacity and radiance, per child tile
    std::array<gl::Buffer, gpu::kAccumPlanes> accum_;
    std::size_t fragmentCapacity_ = 0, nodeCapacity_ = 0;
    std::vector<render::DrawRange> batches_;

    Grid grid_;
    OctreeStats stats_;
    bool built_ = false;
    OctreeSettings builtWith_;
};

}  // namespace svogi::voxel

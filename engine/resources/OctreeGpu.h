#pragma once
// The built octree as the passes that read it see it (light injection, cone tracing, the debug views): the
// names of its buffers, bound at their interop.h binding points, and what a pass needs to walk it level by
// level. The builder (engine/voxel/) owns every buffer and fills this in after each build; a pass receives it
// from the frame and never sees the builder.
#include <cstdint>

#include "gl/Objects.h"
#include "gl/Program.h"
#include "gl/UniformBlock.h"
#include "octree/Octree.h"
#include "shared/interop.h"

namespace svogi::res {

// Barriers after each octree dispatch: its writes are read as storage, indirect arguments and uniforms.
inline constexpr GLbitfield kOctreeBarriers = GL_SHADER_STORAGE_BARRIER_BIT | GL_COMMAND_BARRIER_BIT |
                                              GL_UNIFORM_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT;

struct OctreeGpu {
    bool built = false;
    octree::Grid grid;
    std::uint32_t batches = 0;        // level ranges per level (one per triangle batch)
    std::uint32_t fragmentCount = 0;  // voxel fragments in the list (the last batch's)
    gpu::OctreeParams params{};       // the build's grid, dims and emission scale; batch.maxGroupsX
    GLuint paramsBlock = 0;           // a UBO holding `params`
    GLuint child = 0, tilePos = 0, ranges = 0, albedo = 0, normal = 0, emission = 0, radiance = 0,
           tileData = 0, topMap = 0;
    GLuint fragments = 0;
    GLuint dispatchArgs = 0;  // glDispatchComputeIndirect records: gpu::slotNodes(range) per level range
    GLuint drawArgs = 0;      // glDrawArraysIndirect records, one per level range

    int levels() const { return grid.levels; }
    // The params UBO at kUboPass, the node buffers at their kSsbo* bindings.
    void bindForReading() const;
    void bindFragments() const { glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kSsboFragments, fragments); }
};

// Runs `program` over the nodes of `level`, once per level range (one per batch), a thread per node, with
// `block` (bound at kUboPass in place of the build's) naming the range. For passes that walk the tree level
// by level (light injection, radiance mipmap) and the build itself.
void dispatchLevel(const OctreeGpu& tree, gl::UniformBlock<gpu::OctreeParams>& block,
                   const gl::Program& program, std::uint32_t level);

}  // namespace svogi::res

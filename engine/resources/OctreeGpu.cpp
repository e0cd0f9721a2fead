#include "resources/OctreeGpu.h"

namespace svogi::res {

void OctreeGpu::bindForReading() const {
    glBindBufferBase(GL_UNIFORM_BUFFER, gpu::kUboPass, paramsBlock);
    const std::pair<GLuint, GLuint> buffers[] = {
        {gpu::kSsboNodeChild, child},       {gpu::kSsboTilePos, tilePos},
        {gpu::kSsboLevelInfo, ranges},      {gpu::kSsboNodeAlbedo, albedo},
        {gpu::kSsboNodeNormal, normal},     {gpu::kSsboNodeEmission, emission},
        {gpu::kSsboNodeRadiance, radiance}, {gpu::kSsboTileData, tileData},
        {gpu::kSsboTopMap, topMap}};
    for (const auto& [binding, buffer] : buffers) glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding, buffer);
}

void dispatchLevel(const OctreeGpu& tree, gl::UniformBlock<gpu::OctreeParams>& block,
                   const gl::Program& program, std::uint32_t level) {
    tree.bindForReading();
    block.bind(gpu::kUboPass);
    glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, tree.dispatchArgs);
    gpu::OctreeParams p = tree.params;
    for (std::uint32_t b = 0; b < tree.batches; ++b) {
        const std::uint32_t r = gpu::rangeIndex(b, level);
        p.batch = b;
        p.level = level;
        p.range = r;
        block.update(p);
        program.use();
        glDispatchComputeIndirect(static_cast<GLintptr>(gpu::slotNodes(r) * sizeof(gpu::DispatchArgs)));
        glMemoryBarrier(kOctreeBarriers);
    }
}

}  // namespace svogi::res

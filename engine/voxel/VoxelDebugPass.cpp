#include "voxel/VoxelDebugPass.h"

#include <glm/gtc/type_ptr.hpp>
#include <imgui.h>

#include <algorithm>

#include "gl/State.h"
#include "ui/SettingsUi.h"

namespace svogi::voxel {

// The level slider stops at the tree's leaves; -1 (the default) follows the leaves as the resolution changes.
void VoxelDebugPass::drawUi(int maxLevel) {
    if (settings.level < 0 || settings.level > maxLevel) settings.level = -1;
    const int shown = settings.level < 0 ? maxLevel : settings.level;
    VoxelDebugSettings s = settings;
    s.level = shown;
    if (ui::drawSettings(s)) {
        if (s.level != shown) settings.level = std::min(s.level, maxLevel);
        s.level = settings.level;
        settings = s;
    }
}

VoxelDebugPass::VoxelDebugPass(gl::ProgramRegistry& programs)
    : registry_(programs),
      program_(
          {{GL_VERTEX_SHADER, "voxel/debug_boxes.vert"}, {GL_FRAGMENT_SHADER, "voxel/debug_boxes.frag"}}) {
    registry_.add(&program_);
    GLuint vao = 0;
    glCreateVertexArrays(1, &vao);
    vao_ = gl::VertexArray(vao);
}

VoxelDebugPass::~VoxelDebugPass() {
    registry_.remove(&program_);
}

void VoxelDebugPass::render(const res::OctreeGpu& octree, bool fragments, const gl::Texture& target,
                            const gl::Texture& sceneDepth, const glm::mat4& viewProj,
                            platform::Profiler& profiler) {
    platform::Profiler::Scope scope(profiler, "voxel_debug");
    const int w = target.desc().width, h = target.desc().height;
    if (!depth_ || depth_.desc().width != w || depth_.desc().height != h || fboColor_ != target.id() ||
        depthSourceId_ != sceneDepth.id()) {
        depth_ = gl::Texture({GL_TEXTURE_2D, GL_DEPTH_COMPONENT32F, w, h, 1, 1}, "voxelDebug.depth");
        fbo_ = gl::Framebuffer({&target}, &depth_, "voxelDebug");
        depthSource_ = gl::Framebuffer({}, &sceneDepth, "voxelDebug.sceneDepth");
        fboColor_ = target.id();
        depthSourceId_ = sceneDepth.id();
    }
    gl::RasterState state;
    state.depthTest = true;
    state.depthWrite = true;
    state.depthFunc = GL_LEQUAL;
    state.cullBackFaces = !settings.wireframe && !fragments;
    state.viewportWidth = w;
    state.viewportHeight = h;
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
    gl::apply(state);  // before clearing: clears obey the depth and colour masks
    if (settings.overScene) {
        glBlitNamedFramebuffer(depthSource_.id(), fbo_.id(), 0, 0, w, h, 0, 0, w, h, GL_DEPTH_BUFFER_BIT,
                               GL_NEAREST);
    } else {
        const float black[4] = {0, 0, 0, 1};
        glClearNamedFramebufferfv(fbo_.id(), GL_COLOR, 0, black);
        const float one = 1.0f;
        glClearNamedFramebufferfv(fbo_.id(), GL_DEPTH, 0, &one);
    }
    if (!octree.built) return;
    glEnable(GL_PROGRAM_POINT_SIZE);
    octree.bindForReading();
    glBindVertexArray(vao_.id());
    program_.use();
    glProgramUniformMatrix4fv(program_.id(), gpu::kLocDebugViewProj, 1, GL_FALSE, glm::value_ptr(viewProj));
    const int L = octree.levels();
    const std::uint32_t color = static_cast<std::uint32_t>(settings.color);
    if (fragments) {
        octree.bindFragments();
        glProgramUniform1ui(program_.id(), gpu::kLocDebugRange, 0);
        glProgramUniform1ui(program_.id(), gpu::kLocDebugLevel, static_cast<std::uint32_t>(L));
        glProgramUniform1ui(program_.id(), gpu::kLocDebugColor, color);
        glProgramUniform1ui(program_.id(), gpu::kLocDebugMode, gpu::kDebugModePoints);
        glDrawArraysInstanced(GL_POINTS, 0, 1, static_cast<GLsizei>(octree.fragmentCount));
    } else {
        const std::uint32_t level =
            static_cast<std::uint32_t>(settings.level < 0 ? L : std::min(settings.level, L));
        glBindBuffer(GL_DRAW_INDIRECT_BUFFER, octree.drawArgs);
        for (std::uint32_t b = 0; b < octree.batches; ++b) {
            const std::uint32_t range = gpu::rangeIndex(b, level);
            glProgramUniform1ui(program_.id(), gpu::kLocDebugRange, range);
            glProgramUniform1ui(program_.id(), gpu::kLocDebugLevel, level);
            glProgramUniform1ui(program_.id(), gpu::kLocDebugColor, color);
            glProgramUniform1ui(program_.id(), gpu::kLocDebugMode,
                                settings.wireframe ? gpu::kDebugModeWireframe : gpu::kDebugModeSolid);
            glDrawArraysIndirect(
                settings.wireframe ? GL_LINES : GL_TRIANGLES,
                reinterpret_cast<const void*>(static_cast<uintptr_t>(range * sizeof(gpu::DrawArgs))));
        }
        glBindBuffer(GL_DRAW_INDIRECT_BUFFER, 0);
    }
    glDisable(GL_PROGRAM_POINT_SIZE);
}

}  // namespace svogi::voxel

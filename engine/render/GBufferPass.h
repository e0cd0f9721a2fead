#pragma once
// G-buffer: albedo (sRGB8), shading normal (RGBA16F), roughness/metallic (RGBA8), emission (RGBA16F),
// depth (32F). Single-sided opaque triangles are drawn with back faces culled; double-sided and
// alpha-masked ones without culling.
#include <glm/glm.hpp>

#include "gl/Objects.h"
#include "gl/Program.h"
#include "platform/Profiler.h"
#include "resources/SceneGpu.h"
#include "resources/Surfaces.h"

namespace svogi::render {

class GBufferPass {
  public:
    explicit GBufferPass(gl::ProgramRegistry& programs);
    ~GBufferPass();

    void render(const res::SceneGpu& scene, const glm::mat4& viewProj, int width, int height,
                platform::Profiler& profiler);
    // The targets as the passes that read them see them.
    res::GBufferTextures textures() const {
        return {&albedo_, &normal_, &material_, &emission_, &depth_, width_, height_};
    }

  private:
    gl::ProgramRegistry& registry_;
    gl::Program program_;
    gl::Texture albedo_, normal_, material_, emission_, depth_;
    gl::Framebuffer fbo_;
    int width_ = 0, height_ = 0;
};

}  // namespace svogi::render

#pragma once
// G-buffer: albedo (sRGB8), shading normal (RGBA16F), roughness/metallic (RGBA8), emission (RGBA16F),
// depth (32F). Single-sided opaque triangles are drawn with back faces culled; double-sided and
// alpha-masked ones without culling.
#include <glm/glm.hpp>

#include "gl/Objects.h"
#include "gl/Program.h"
#include "platform/Profiler.h"
#include "render/SceneGpu.h"

namespace svogi::render {

class GBufferPass {
  public:
    explicit GBufferPass(gl::ProgramRegistry& programs);
    ~GBufferPass();

    void render(const SceneGpu& scene, const glm::mat4& viewProj, int width, int height,
                platform::Profiler& profiler);
    void bindForReading() const;  // textures at the kTexGbuf* units

    const gl::Texture& albedo() const { return albedo_; }
    const gl::Texture& normal() const { return normal_; }
    const gl::Texture& depth() const { return depth_; }
    int width() const { return width_; }
    int height() const { return height_; }

  private:
    gl::ProgramRegistry& registry_;
    gl::Program program_;
    gl::Texture albedo_, normal_, material_, emission_, depth_;
    gl::Framebuffer fbo_;
    int width_ = 0, height_ = 0;
};

}  // namespace svogi::render

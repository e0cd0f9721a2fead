#pragma once
// Sun shadow map: one orthographic depth map fitted around the scene's bounding sphere (the scene is
// static, so one map covers it at a fixed texel size). Alpha-masked materials are cut out here too.
#include <glm/glm.hpp>

#include "gl/Objects.h"
#include "gl/Program.h"
#include "platform/Profiler.h"
#include "resources/SceneGpu.h"
#include "resources/Surfaces.h"

namespace svogi::render {

struct ShadowSettings {
    int resolution = 2048;      //!< shadow map size in texels, 256..8192
    float pcfRadius = 1.0f;     //!< PCF kernel radius in texels (taps: (2r+1)^2 bilinear), 0..3
    float normalOffset = 1.5f;  //!< receiver offset along the normal, in shadow texels, 0..5
    float depthBias = 0.0002f;  //!< constant depth bias in shadow-map depth units, 0..0.01
    float slopeBias = 2.0f;     //!< glPolygonOffset factor while drawing the map, 0..8
    void drawUi();
};

class ShadowPass {
  public:
    explicit ShadowPass(gl::ProgramRegistry& programs);
    ~ShadowPass();
    ShadowSettings settings;

    // Draws the map for a sun travelling along `sunDirection`.
    void render(const res::SceneGpu& scene, const glm::vec3& sunDirection, platform::Profiler& profiler);
    // The map as the passes that read it see it.
    res::ShadowMap output() const { return {&map_, &sampler_, worldToClip_, texelWorld_}; }
    void drawUi() { settings.drawUi(); }

  private:
    gl::ProgramRegistry& registry_;
    gl::Program opaque_, masked_;
    gl::Texture map_;
    gl::Framebuffer fbo_;
    gl::Sampler sampler_;
    glm::mat4 worldToClip_{1.0f};
    float texelWorld_ = 0.0f;
};

}  // namespace svogi::render

#pragma once
// Sun shadow map: one orthographic depth map fitted around the scene's bounding sphere (the scene is
// static, so one map covers it at a fixed texel size). Alpha-masked materials are cut out here too.
#include <glm/glm.hpp>

#include "gl/Objects.h"
#include "gl/Program.h"
#include "platform/Profiler.h"
#include "settings/Field.h"
#include "resources/SceneGpu.h"
#include "resources/Surfaces.h"

namespace svogi::render {

// Defaults here; range, unit and help in fields().
struct ShadowSettings {
    int resolution = 2048;
    float pcfRadius = 1.0f;
    float normalOffset = 1.5f;
    float depthBias = 0.0002f;
    float slopeBias = 2.0f;

    static constexpr auto fields() {
        using S = ShadowSettings;
        using settings::field;
        return std::tuple{
            field<&S::resolution>({.key = "resolution",
                                   .label = "shadow map",
                                   .help = "shadow map size",
                                   .unit = "texels",
                                   .min = 256,
                                   .max = 8192,
                                   .cli = "shadow-resolution",
                                   .scale = settings::Scale::Pow2}),
            field<&S::pcfRadius>({.key = "pcf_radius",
                                  .label = "PCF radius",
                                  .help = "PCF kernel radius (taps: (2r+1)^2 bilinear)",
                                  .unit = "texels",
                                  .min = 0,
                                  .max = 3}),
            field<&S::normalOffset>({.key = "normal_offset",
                                     .label = "normal offset",
                                     .help = "receiver offset along the normal",
                                     .unit = "texels",
                                     .min = 0,
                                     .max = 5}),
            field<&S::depthBias>({.key = "depth_bias",
                                  .label = "depth bias",
                                  .help = "constant depth bias in shadow-map depth units",
                                  .min = 0,
                                  .max = 0.01,
                                  .scale = settings::Scale::Log}),
            field<&S::slopeBias>({.key = "slope_bias",
                                  .label = "slope bias",
                                  .help = "glPolygonOffset factor while drawing the map",
                                  .min = 0,
                                  .max = 8}),
        };
    }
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
    void drawUi();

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

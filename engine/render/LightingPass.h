#pragma once
// Deferred lighting into an RGBA16F HDR target: direct light, emission, and the indirect slot filled by the
// GI pass. One program per view, compiled on first use (the view is a shader define).
#include <glm/glm.hpp>

#include <map>
#include <memory>

#include "gl/Objects.h"
#include "gl/Program.h"
#include "gl/UniformBlock.h"
#include "platform/Profiler.h"
#include "settings/Field.h"
#include "resources/Surfaces.h"
#include "shared/interop.h"

namespace svogi::render {

struct LightingSettings {
    glm::vec3 skyRadiance{0.35f, 0.5f, 0.8f};

    static constexpr auto fields() {
        return std::tuple{settings::field<&LightingSettings::skyRadiance>(
            {.key = "sky_radiance",
             .label = "sky radiance",
             .help = "background radiance behind the scene (final view only)",
             .min = 0,
             .max = 10})};
    }
};

struct IndirectInput {
    const gl::Texture* diffuse = nullptr;   // rgb indirect diffuse radiance, a AO; null: no indirect light
    const gl::Texture* specular = nullptr;  // rgb indirect specular radiance
    float diffuseStrength = 1.0f, specularStrength = 1.0f, aoStrength = 0.0f;
};

class LightingPass {
  public:
    explicit LightingPass(gl::ProgramRegistry& programs);
    ~LightingPass();
    LightingSettings settings;

    // `view`: one of the SVOGI_VIEW_* ids (compiled into the shader).
    void render(const res::GBufferTextures& gbuffer, const res::ShadowMap& shadow,
                const IndirectInput& indirect, int view, platform::Profiler& profiler);
    const gl::Texture& hdr() const { return hdr_; }
    void drawUi();

  private:
    gl::Program& program(int view);

    gl::ProgramRegistry& registry_;
    std::map<int, std::unique_ptr<gl::Program>> programs_;
    gl::Texture hdr_;
    gl::Framebuffer fbo_;
    gl::VertexArray emptyVao_;
    gl::UniformBlock<gpu::LightingParams> params_;
};

}  // namespace svogi::render

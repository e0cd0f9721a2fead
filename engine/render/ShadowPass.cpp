#include "render/ShadowPass.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <imgui.h>

#include "gl/State.h"
#include "ui/SettingsUi.h"
#include "shared/interop.h"

namespace svogi::render {

void ShadowPass::drawUi() {
    ui::drawSettings(settings);
}

ShadowPass::ShadowPass(gl::ProgramRegistry& programs)
    : registry_(programs),
      opaque_({{GL_VERTEX_SHADER, "render/scene.vert"}, {GL_FRAGMENT_SHADER, "render/shadow_opaque.frag"}}),
      masked_({{GL_VERTEX_SHADER, "render/scene.vert"}, {GL_FRAGMENT_SHADER, "render/shadow_masked.frag"}}) {
    registry_.add(&opaque_);
    registry_.add(&masked_);
    gl::SamplerDesc sd;
    sd.compareFunc = GL_LEQUAL;
    sd.wrap = GL_CLAMP_TO_EDGE;
    sampler_ = gl::Sampler(sd);
}

ShadowPass::~ShadowPass() {
    registry_.remove(&opaque_);
    registry_.remove(&masked_);
}

void ShadowPass::render(const res::SceneGpu& scene, const glm::vec3& sunDirection,
                        platform::Profiler& profiler) {
    platform::Profiler::Scope scope(profiler, "shadow");
    if (!map_ || map_.desc().width != settings.resolution) {
        map_ = gl::Texture(
            {GL_TEXTURE_2D, GL_DEPTH_COMPONENT32F, settings.resolution, settings.resolution, 1, 1},
            "shadow.map");
        fbo_ = gl::Framebuffer({}, &map_, "shadow.fbo");
    }
    const glm::vec3 center = scene.bounds().center();
    const float radius = 0.5f * glm::length(scene.bounds().size()) * 1.01f + 1e-3f;
    const glm::vec3 dir = glm::normalize(sunDirection);
    const glm::vec3 up = std::abs(dir.y) > 0.99f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    const glm::mat4 view = glm::lookAt(center - dir * radius * 2.0f, center, up);
    const glm::mat4 proj = glm::ortho(-radius, radius, -radius, radius, radius, radius * 3.0f);
    worldToClip_ = proj * view;
    texelWorld_ = 2.0f * radius / static_cast<float>(settings.resolution);

    gl::RasterState state;
    state.depthTest = true;
    state.depthWrite = true;
    state.colorWrite = false;
    state.polygonOffsetFactor = settings.slopeBias;
    state.polygonOffsetUnits = 1.0f;
    state.viewportWidth = state.viewportHeight = settings.resolution;
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
    gl::apply(state);
    const float one = 1.0f;
    glClearNamedFramebufferfv(fbo_.id(), GL_DEPTH, 0, &one);
    scene.bind();
    // No culling: thin closed walls must cast shadows from either side.
    opaque_.use();
    glProgramUniformMatrix4fv(opaque_.id(), gpu::kLocViewProj, 1, GL_FALSE, glm::value_ptr(worldToClip_));
    scene.draw(scene.opaqueSingleSided);
    scene.draw(scene.opaqueDoubleSided);
    masked_.use();
    glProgramUniformMatrix4fv(masked_.id(), gpu::kLocViewProj, 1, GL_FALSE, glm::value_ptr(worldToClip_));
    scene.draw(scene.masked);
}

}  // namespace svogi::render

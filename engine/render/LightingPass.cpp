#include "render/LightingPass.h"

#include <glm/gtc/type_ptr.hpp>
#include <imgui.h>

#include "gl/State.h"
#include "ui/SettingsUi.h"
#include "shared/interop.h"

namespace svogi::render {

void LightingPass::drawUi() {
    ui::drawSettings(settings);
}

LightingPass::LightingPass(gl::ProgramRegistry& programs) : registry_(programs) {
    GLuint vao = 0;
    glCreateVertexArrays(1, &vao);
    emptyVao_ = gl::VertexArray(vao);
}

LightingPass::~LightingPass() {
    for (auto& [k, p] : programs_) registry_.remove(p.get());
}

gl::Program& LightingPass::program(int kind) {
    auto it = programs_.find(kind);
    if (it == programs_.end()) {
        auto p = std::make_unique<gl::Program>(
            std::vector<gl::ShaderStage>{{GL_VERTEX_SHADER, "render/fullscreen.vert"},
                                         {GL_FRAGMENT_SHADER, "render/lighting.frag"}},
            std::vector<std::string>{"SVOGI_VIEW=" + std::to_string(kind)});
        registry_.add(p.get());
        it = programs_.emplace(kind, std::move(p)).first;
    }
    return *it->second;
}

void LightingPass::render(const res::GBufferTextures& gbuffer, const res::ShadowMap& shadow,
                          const IndirectInput& indirect, int view, platform::Profiler& profiler) {
    platform::Profiler::Scope scope(profiler, "lighting");
    const int w = gbuffer.width, h = gbuffer.height;
    if (!hdr_ || hdr_.desc().width != w || hdr_.desc().height != h) {
        hdr_ = gl::Texture({GL_TEXTURE_2D, GL_RGBA16F, w, h, 1, 1}, "hdr");
        fbo_ = gl::Framebuffer({&hdr_}, nullptr, "hdr");
    }
    gl::RasterState state;
    state.viewportWidth = w;
    state.viewportHeight = h;
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
    gl::apply(state);
    gbuffer.bindForReading();
    shadow.bind();
    // Without GI the slots hold any texture: the shader does not read them (indirect.x = 0).
    glBindTextureUnit(gpu::kTexIndirect, indirect.diffuse ? indirect.diffuse->id() : gbuffer.albedo->id());
    glBindTextureUnit(gpu::kTexIndirectSpecular,
                      indirect.specular ? indirect.specular->id() : gbuffer.albedo->id());
    glBindSampler(gpu::kTexIndirect, 0);
    glBindSampler(gpu::kTexIndirectSpecular, 0);
    gl::Program& p = program(view);
    p.use();
    gpu::LightingParams params{};
    params.skyRadiance = settings.skyRadiance;
    params.indirectEnabled = indirect.diffuse ? 1u : 0u;
    params.diffuseStrength = indirect.diffuseStrength;
    params.specularStrength = indirect.specularStrength;
    params.aoStrength = indirect.aoStrength;
    params_.update(params);
    params_.bind(gpu::kUboPass);
    glBindVertexArray(emptyVao_.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

}  // namespace svogi::render

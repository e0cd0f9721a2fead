#include "render/ToneMapPass.h"

#include <imgui.h>

#include <cmath>

#include "gl/State.h"
#include "ui/SettingsUi.h"
#include "shared/interop.h"

namespace svogi::render {

void ToneMapPass::drawUi() {
    ui::drawSettings(settings);
}

ToneMapPass::ToneMapPass(gl::ProgramRegistry& programs) : registry_(programs) {
    GLuint vao = 0;
    glCreateVertexArrays(1, &vao);
    emptyVao_ = gl::VertexArray(vao);
}

ToneMapPass::~ToneMapPass() {
    for (auto& [k, p] : programs_) registry_.remove(p.get());
}

gl::Program& ToneMapPass::program(int kind, bool toneMapped) {
    auto it = programs_.find(kind);
    if (it == programs_.end()) {
        auto p = std::make_unique<gl::Program>(
            std::vector<gl::ShaderStage>{{GL_VERTEX_SHADER, "render/fullscreen.vert"},
                                         {GL_FRAGMENT_SHADER, "render/tonemap.frag"}},
            std::vector<std::string>{"SVOGI_VIEW=" + std::to_string(kind),
                                     std::string("SVOGI_TONE_MAPPED=") + (toneMapped ? "1" : "0")});
        registry_.add(p.get());
        it = programs_.emplace(kind, std::move(p)).first;
    }
    return *it->second;
}

void ToneMapPass::render(const gl::Texture& hdr, int view, bool toneMapped, platform::Profiler& profiler) {
    platform::Profiler::Scope scope(profiler, "tonemap");
    const int w = hdr.desc().width, h = hdr.desc().height;
    if (!ldr_ || ldr_.desc().width != w || ldr_.desc().height != h) {
        ldr_ = gl::Texture({GL_TEXTURE_2D, GL_RGBA8, w, h, 1, 1}, "ldr");
        fbo_ = gl::Framebuffer({&ldr_}, nullptr, "ldr");
    }
    gl::RasterState state;
    state.viewportWidth = w;
    state.viewportHeight = h;
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
    gl::apply(state);
    hdr.bind(gpu::kTexHdr);
    glBindSampler(gpu::kTexHdr, 0);
    gl::Program& p = program(view, toneMapped);
    p.use();
    gpu::ToneMapParams params{};
    params.exposure = std::exp2(settings.exposureEv);
    params.toneOperator = static_cast<std::uint32_t>(settings.op);
    params.depthScale = settings.depthScale;
    params_.update(params);
    params_.bind(gpu::kUboPass);
    glBindVertexArray(emptyVao_.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

}  // namespace svogi::render

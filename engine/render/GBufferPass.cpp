#include "render/GBufferPass.h"

#include <glm/gtc/type_ptr.hpp>

#include "gl/State.h"
#include "shared/interop.h"

namespace svogi::render {

GBufferPass::GBufferPass(gl::ProgramRegistry& programs)
    : registry_(programs),
      program_({{GL_VERTEX_SHADER, "render/scene.vert"}, {GL_FRAGMENT_SHADER, "render/gbuffer.frag"}}) {
    registry_.add(&program_);
}

GBufferPass::~GBufferPass() {
    registry_.remove(&program_);
}

void GBufferPass::render(const res::SceneGpu& scene, const glm::mat4& viewProj, int width, int height,
                         platform::Profiler& profiler) {
    platform::Profiler::Scope scope(profiler, "gbuffer");
    if (width != width_ || height != height_) {
        width_ = width;
        height_ = height;
        albedo_ = gl::Texture({GL_TEXTURE_2D, GL_SRGB8_ALPHA8, width, height, 1, 1}, "gbuffer.albedo");
        normal_ = gl::Texture({GL_TEXTURE_2D, GL_RGBA16F, width, height, 1, 1}, "gbuffer.normal");
        material_ = gl::Texture({GL_TEXTURE_2D, GL_RGBA8, width, height, 1, 1}, "gbuffer.material");
        emission_ = gl::Texture({GL_TEXTURE_2D, GL_RGBA16F, width, height, 1, 1}, "gbuffer.emission");
        depth_ = gl::Texture({GL_TEXTURE_2D, GL_DEPTH_COMPONENT32F, width, height, 1, 1}, "gbuffer.depth");
        fbo_ = gl::Framebuffer({&albedo_, &normal_, &material_, &emission_}, &depth_, "gbuffer");
    }
    gl::RasterState state;
    state.depthTest = true;
    state.depthWrite = true;
    state.srgbEncode = true;  // albedo is stored sRGB-encoded, written linear
    state.viewportWidth = width;
    state.viewportHeight = height;
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
    gl::apply(state);
    const float zero[4] = {0, 0, 0, 0};
    for (int i = 0; i < 4; ++i) glClearNamedFramebufferfv(fbo_.id(), GL_COLOR, i, zero);
    const float one = 1.0f;
    glClearNamedFramebufferfv(fbo_.id(), GL_DEPTH, 0, &one);

    scene.bind();
    program_.use();
    glProgramUniformMatrix4fv(program_.id(), gpu::kLocViewProj, 1, GL_FALSE, glm::value_ptr(viewProj));
    state.cullBackFaces = true;
    gl::apply(state);
    scene.draw(scene.opaqueSingleSided);
    state.cullBackFaces = false;
    gl::apply(state);
    scene.draw(scene.opaqueDoubleSided);
    scene.draw(scene.masked);
}

}  // namespace svogi::render

#pragma once
// HDR to an 8-bit sRGB-encoded target that ImGui draws on and that is written to PNG or the window.
#include <map>
#include <memory>

#include "gl/Objects.h"
#include "gl/Program.h"
#include "gl/UniformBlock.h"
#include "shared/interop.h"
#include "platform/Profiler.h"

namespace svogi::render {

enum class ToneOperator : std::uint32_t {
    None = gpu::kToneNone,
    Reinhard = gpu::kToneReinhard,
    Aces = gpu::kToneAces
};

struct ToneMapSettings {
    float exposureEv = 0.0f;               //!< exposure in stops (x 2^EV) for radiance views, -10..10
    ToneOperator op = ToneOperator::Aces;  //!< tone curve for radiance views
    float depthScale = 5.0f;               //!< depth view shows s / (s + d), metres, 0.1..100
    void drawUi();
};

class ToneMapPass {
  public:
    explicit ToneMapPass(gl::ProgramRegistry& programs);
    ~ToneMapPass();
    ToneMapSettings settings;

    // `view`: one of the SVOGI_VIEW_* ids; `toneMapped`: exposure and the tone curve (radiance views), else
    // the view's own encoding (both compiled into the shader).
    void render(const gl::Texture& hdr, int view, bool toneMapped, platform::Profiler& profiler);
    const gl::Texture& output() const { return ldr_; }
    GLuint framebuffer() const { return fbo_.id(); }
    void drawUi() { settings.drawUi(); }

  private:
    gl::Program& program(int view, bool toneMapped);
    gl::ProgramRegistry& registry_;
    std::map<int, std::unique_ptr<gl::Program>> programs_;
    gl::Texture ldr_;
    gl::Framebuffer fbo_;
    gl::VertexArray emptyVao_;
    gl::UniformBlock<gpu::ToneMapParams> params_;
};

}  // namespace svogi::render

#pragma once
// HDR to an 8-bit sRGB-encoded target that ImGui draws on and that is written to PNG or the window.
#include <map>
#include <memory>

#include "gl/Objects.h"
#include "gl/Program.h"
#include "gl/UniformBlock.h"
#include "shared/interop.h"
#include "platform/Profiler.h"
#include "settings/Field.h"

namespace svogi::render {

enum class ToneOperator : std::uint32_t {
    None = gpu::kToneNone,
    Reinhard = gpu::kToneReinhard,
    Aces = gpu::kToneAces
};

struct ToneMapSettings {
    float exposureEv = 0.0f;
    ToneOperator op = ToneOperator::Aces;
    float depthScale = 5.0f;

    static constexpr auto fields() {
        using S = ToneMapSettings;
        using settings::field;
        return std::tuple{
            field<&S::exposureEv>({.key = "exposure_ev",
                                   .label = "exposure (EV)",
                                   .help = "exposure in stops (x 2^EV) for radiance views",
                                   .unit = "EV",
                                   .min = -10,
                                   .max = 10,
                                   .cli = "exposure"}),
            field<&S::op>({.key = "tone_curve",
                           .label = "tone curve",
                           .help = "tone curve for radiance views",
                           .cli = "tone-curve",
                           .choices = "none|reinhard|aces"}),
            field<&S::depthScale>({.key = "depth_scale",
                                   .label = "depth scale",
                                   .help = "the depth view shows s / (s + d)",
                                   .unit = "m",
                                   .min = 0.1,
                                   .max = 100,
                                   .scale = settings::Scale::Log}),
        };
    }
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
    void drawUi();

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

#pragma once
// A GL 4.5 core context with no window, through EGL: Mesa's surfaceless platform here, the EGL device
// platform on NVIDIA servers. Rendering goes to framebuffer objects.
#include <memory>
#include <string>

#include "platform/GlContext.h"

namespace svogi::platform {

enum class EglPlatform { Auto, Surfaceless, Device };

// Parses "auto" | "surfaceless" | "device"; throws std::invalid_argument otherwise.
EglPlatform parseEglPlatform(const std::string& name);

class HeadlessContext {
  public:
    // Auto picks a hardware EGL device when there is one, else the surfaceless platform. The environment
    // variable SVOGI_EGL_PLATFORM overrides Auto. Throws std::runtime_error with the reason on failure.
    explicit HeadlessContext(EglPlatform platform = EglPlatform::Auto);
    ~HeadlessContext();
    HeadlessContext(const HeadlessContext&) = delete;
    HeadlessContext& operator=(const HeadlessContext&) = delete;

    const ContextInfo& info() const { return info_; }
    DebugOutput& debug() { return *debug_; }
    const std::string& platformName() const { return platformName_; }

  private:
    void* display_ = nullptr;
    void* context_ = nullptr;
    std::string platformName_;
    ContextInfo info_;
    std::unique_ptr<DebugOutput> debug_;
};

}  // namespace svogi::platform

#pragma once
// What every GL context gives the renderer: facts about the implementation and the debug-message sink.
// The renderer never creates a context; HeadlessContext (EGL) and Window (GLFW) do, and hand this over.
#include <cstdint>
#include <string>

namespace svogi::platform {

struct ContextInfo {
    std::string vendor;
    std::string renderer;
    std::string version;
    bool softwareRenderer = false;     // llvmpipe / softpipe / swrast
    bool timerQueriesTrusted = false;  // GL_TIME_ELAPSED is wrong on llvmpipe (docs/platform.md)
};

// Receives KHR_debug messages for one context and counts the errors, so tests can fail on any GL error.
class DebugOutput {
  public:
    DebugOutput() = default;
    DebugOutput(const DebugOutput&) = delete;
    DebugOutput& operator=(const DebugOutput&) = delete;

    void install();  // needs a current context; the object must outlive it
    std::uint64_t errorCount() const { return errors_; }
    const std::string& lastError() const { return lastError_; }
    void resetErrors() {
        errors_ = 0;
        lastError_.clear();
    }
    void handle(unsigned source, unsigned type, unsigned id, unsigned severity, const char* message);

  private:
    std::uint64_t errors_ = 0;
    std::string lastError_;
};

ContextInfo queryContextInfo();  // needs a current context

}  // namespace svogi::platform

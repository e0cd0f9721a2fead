#include "platform/GlContext.h"

#include <epoxy/gl.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cctype>

namespace svogi::platform {

namespace {
void GLAPIENTRY debugCallback(GLenum source, GLenum type, GLuint id, GLenum severity, GLsizei /*length*/,
                              const GLchar* message, const void* user) {
    static_cast<DebugOutput*>(const_cast<void*>(user))->handle(source, type, id, severity, message);
}

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}
}  // namespace

void DebugOutput::install() {
    if (!epoxy_has_gl_extension("GL_KHR_debug") && epoxy_gl_version() < 43) {
        spdlog::warn("GL: KHR_debug unavailable, GL errors will not be reported");
        return;
    }
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);  // errors are reported on the call that caused them
    glDebugMessageCallback(debugCallback, this);
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DEBUG_SEVERITY_NOTIFICATION, 0, nullptr, GL_FALSE);
    // Our own push/pop group markers are for tools, not for the log.
    glDebugMessageControl(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_PUSH_GROUP, GL_DONT_CARE, 0, nullptr,
                          GL_FALSE);
    glDebugMessageControl(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_POP_GROUP, GL_DONT_CARE, 0, nullptr,
                          GL_FALSE);
}

void DebugOutput::handle(unsigned /*source*/, unsigned type, unsigned id, unsigned severity,
                         const char* message) {
    if (type == GL_DEBUG_TYPE_ERROR) {
        ++errors_;
        lastError_ = message;
        spdlog::error("GL error {}: {}", id, message);
    } else if (severity == GL_DEBUG_SEVERITY_HIGH || severity == GL_DEBUG_SEVERITY_MEDIUM) {
        spdlog::warn("GL: {}", message);
    } else {
        spdlog::debug("GL: {}", message);
    }
}

ContextInfo queryContextInfo() {
    ContextInfo info;
    auto str = [](GLenum e) {
        const auto* s = reinterpret_cast<const char*>(glGetString(e));
        return std::string(s ? s : "");
    };
    info.vendor = str(GL_VENDOR);
    info.renderer = str(GL_RENDERER);
    info.version = str(GL_VERSION);
    const std::string r = lower(info.renderer);
    info.softwareRenderer = r.find("llvmpipe") != std::string::npos ||
                            r.find("softpipe") != std::string::npos || r.find("swrast") != std::string::npos;
    info.timerQueriesTrusted = !info.softwareRenderer;
    return info;
}

}  // namespace svogi::platform

#include "platform/HeadlessContext.h"

#include <epoxy/egl.h>
#include <epoxy/gl.h>
#include <spdlog/spdlog.h>

#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace svogi::platform {

EglPlatform parseEglPlatform(const std::string& name) {
    if (name == "auto") return EglPlatform::Auto;
    if (name == "surfaceless") return EglPlatform::Surfaceless;
    if (name == "device") return EglPlatform::Device;
    throw std::invalid_argument("unknown EGL platform '" + name + "' (expected auto, surfaceless or device)");
}

namespace {

bool hasExtension(const char* list, const char* name) {
    if (!list) return false;
    const size_t n = std::strlen(name);
    for (const char* p = list; (p = std::strstr(p, name)); p += n)
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
    return false;
}

// First EGL device that is not a software rasterizer, or EGL_NO_DEVICE_EXT.
EGLDeviceEXT findHardwareDevice(bool allowSoftware) {
    const char* clientExts = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!hasExtension(clientExts, "EGL_EXT_device_enumeration") &&
        !hasExtension(clientExts, "EGL_EXT_device_base"))
        return EGL_NO_DEVICE_EXT;
    EGLint count = 0;
    if (!eglQueryDevicesEXT(0, nullptr, &count) || count == 0) return EGL_NO_DEVICE_EXT;
    std::vector<EGLDeviceEXT> devices(static_cast<size_t>(count));
    eglQueryDevicesEXT(count, devices.data(), &count);
    for (EGLDeviceEXT d : devices) {
        const char* exts = eglQueryDeviceStringEXT(d, EGL_EXTENSIONS);
        if (allowSoftware || !hasExtension(exts, "EGL_MESA_device_software")) return d;
    }
    return EGL_NO_DEVICE_EXT;
}

}  // namespace

HeadlessContext::HeadlessContext(EglPlatform platform) : debug_(std::make_unique<DebugOutput>()) {
    if (const char* env = std::getenv("SVOGI_EGL_PLATFORM"); env && platform == EglPlatform::Auto)
        platform = parseEglPlatform(env);

    const char* clientExts = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    EGLDisplay display = EGL_NO_DISPLAY;
    if (platform == EglPlatform::Auto || platform == EglPlatform::Device) {
        if (hasExtension(clientExts, "EGL_EXT_platform_device")) {
            EGLDeviceEXT device = findHardwareDevice(platform == EglPlatform::Device);
            if (device != EGL_NO_DEVICE_EXT) {
                display = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
                platformName_ = "device";
            }
        }
        if (display == EGL_NO_DISPLAY && platform == EglPlatform::Device)
            throw std::runtime_error("EGL: no EGL device available (EGL_EXT_platform_device)");
    }
    if (display == EGL_NO_DISPLAY) {
        if (!hasExtension(clientExts, "EGL_MESA_platform_surfaceless"))
            throw std::runtime_error("EGL: neither a hardware EGL device nor EGL_MESA_platform_surfaceless");
        display = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        platformName_ = "surfaceless";
    }
    if (display == EGL_NO_DISPLAY) throw std::runtime_error("EGL: eglGetPlatformDisplay failed");

    EGLint major = 0, minor = 0;
    if (!eglInitialize(display, &major, &minor))
        throw std::runtime_error("EGL: eglInitialize failed (error 0x" + std::to_string(eglGetError()) + ")");
    display_ = display;
    if (!eglBindAPI(EGL_OPENGL_API)) throw std::runtime_error("EGL: OpenGL API not supported");

    const char* displayExts = eglQueryString(display, EGL_EXTENSIONS);
    EGLConfig config = EGL_NO_CONFIG_KHR;
    if (!hasExtension(displayExts, "EGL_KHR_no_config_context")) {
        const EGLint configAttribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                        EGL_OPENGL_BIT, EGL_NONE};
        EGLint n = 0;
        if (!eglChooseConfig(display, configAttribs, &config, 1, &n) || n == 0)
            throw std::runtime_error("EGL: no OpenGL-renderable config");
    }
    const EGLint contextAttribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                     4,
                                     EGL_CONTEXT_MINOR_VERSION,
                                     5,
                                     EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                     EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                     EGL_CONTEXT_OPENGL_DEBUG,
                                     EGL_TRUE,
                                     EGL_NONE};
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttribs);
    if (context == EGL_NO_CONTEXT)
        throw std::runtime_error("EGL: could not create an OpenGL 4.5 core context");
    context_ = context;
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context))
        throw std::runtime_error(
            "EGL: eglMakeCurrent without a surface failed (EGL_KHR_surfaceless_context)");

    info_ = queryContextInfo();
    debug_->install();
    spdlog::info("GL: {} ({}, EGL {})", info_.renderer, info_.version, platformName_);
}

HeadlessContext::~HeadlessContext() {
    if (display_) {
        eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (context_) eglDestroyContext(display_, context_);
        eglTerminate(display_);
    }
}

}  // namespace svogi::platform

#pragma once
// A GLFW window with a current GL 4.5 core context. Input is read by the caller through handle().
#include <memory>
#include <string>

#include "platform/GlContext.h"

struct GLFWwindow;

namespace svogi::platform {

class Window {
  public:
    // Throws std::runtime_error when GLFW cannot start (no display) or the context cannot be made.
    Window(int width, int height, const std::string& title);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    GLFWwindow* handle() const { return window_; }
    const ContextInfo& info() const { return info_; }
    DebugOutput& debug() { return *debug_; }
    bool shouldClose() const;
    void pollEvents();
    void swapBuffers();
    void framebufferSize(int& width, int& height) const;

  private:
    GLFWwindow* window_ = nullptr;
    ContextInfo info_;
    std::unique_ptr<DebugOutput> debug_;
};

}  // namespace svogi::platform

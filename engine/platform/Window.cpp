#include "platform/Window.h"

#include <epoxy/gl.h>
#include <GLFW/glfw3.h>
#include <spdlog/spdlog.h>

#include <stdexcept>

namespace svogi::platform {

namespace {
std::string lastGlfwError() {
    const char* description = nullptr;
    glfwGetError(&description);
    return description ? description : "unknown error";
}
}  // namespace

Window::Window(int width, int height, const std::string& title) : debug_(std::make_unique<DebugOutput>()) {
    if (!glfwInit()) throw std::runtime_error("GLFW: cannot initialise (" + lastGlfwError() + ")");
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, GLFW_TRUE);
    window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (!window_) {
        const std::string why = lastGlfwError();
        glfwTerminate();
        throw std::runtime_error("GLFW: cannot create a GL 4.5 core window (" + why + ")");
    }
    glfwMakeContextCurrent(window_);
    glfwSwapInterval(1);
    info_ = queryContextInfo();
    debug_->install();
    spdlog::info("GL: {} ({}, GLFW window)", info_.renderer, info_.version);
}

Window::~Window() {
    if (window_) glfwDestroyWindow(window_);
    glfwTerminate();
}

bool Window::shouldClose() const {
    return glfwWindowShouldClose(window_);
}
void Window::pollEvents() {
    glfwPollEvents();
}
void Window::swapBuffers() {
    glfwSwapBuffers(window_);
}
void Window::framebufferSize(int& width, int& height) const {
    glfwGetFramebufferSize(window_, &width, &height);
}

}  // namespace svogi::platform

#pragma once
// Dear ImGui on top of a frame: with the GLFW backend in a window, or with only the OpenGL3 backend when
// headless (`svogi render --ui`), where the display size is set by hand and no input arrives.
#include <epoxy/gl.h>

struct GLFWwindow;

namespace svogi::ui {

class ImGuiLayer {
  public:
    explicit ImGuiLayer(GLFWwindow* window);  // null: headless
    ~ImGuiLayer();
    ImGuiLayer(const ImGuiLayer&) = delete;
    ImGuiLayer& operator=(const ImGuiLayer&) = delete;

    void beginFrame(int width, int height, float dtSeconds);
    void render(GLuint framebuffer, int width, int height);  // ImGui::Render + draw into the framebuffer
    bool wantsMouse() const;
    bool wantsKeyboard() const;

  private:
    GLFWwindow* window_;
};

}  // namespace svogi::ui

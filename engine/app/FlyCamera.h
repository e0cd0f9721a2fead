#pragma once
// Free-fly camera for `svogi view`: WASD to move, Q/E down/up, Shift faster, right mouse button to look.
#include <glm/glm.hpp>

#include "scene/Scene.h"

struct GLFWwindow;

namespace svogi::app {

struct FlyCamera {
    glm::vec3 position{0.0f};
    float yaw = 0.0f;    // radians around +Y; 0 looks along -Z
    float pitch = 0.0f;  // radians
    float yfov = 1.0f;
    float speed = 3.0f;  // metres per second

    glm::vec3 forward() const;
    void lookAt(const glm::vec3& target);
    void setFrom(const scene::Camera& c);
    // Returns true when the camera moved.
    bool update(GLFWwindow* window, float dt, bool mouseFree, bool keysFree);

  private:
    double lastX_ = 0.0, lastY_ = 0.0;
    bool dragging_ = false;
};

}  // namespace svogi::app

#include "app/FlyCamera.h"

#include <GLFW/glfw3.h>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace svogi::app {

glm::vec3 FlyCamera::forward() const {
    return glm::vec3(-std::sin(yaw) * std::cos(pitch), std::sin(pitch), -std::cos(yaw) * std::cos(pitch));
}

void FlyCamera::lookAt(const glm::vec3& target) {
    const glm::vec3 d = glm::normalize(target - position);
    pitch = std::asin(glm::clamp(d.y, -1.0f, 1.0f));
    yaw = std::atan2(-d.x, -d.z);
}

void FlyCamera::setFrom(const scene::Camera& c) {
    position = c.position;
    yfov = c.yfov;
    lookAt(c.position + c.forward());
}

bool FlyCamera::update(GLFWwindow* w, float dt, bool mouseFree, bool keysFree) {
    bool moved = false;
    double x = 0.0, y = 0.0;
    glfwGetCursorPos(w, &x, &y);
    const bool rmb = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
    if (rmb && (dragging_ || mouseFree)) {
        if (dragging_) {
            yaw -= static_cast<float>(x - lastX_) * 0.003f;
            pitch = glm::clamp(pitch - static_cast<float>(y - lastY_) * 0.003f, -1.55f, 1.55f);
            moved = moved || x != lastX_ || y != lastY_;
        }
        dragging_ = true;
    } else {
        dragging_ = false;
    }
    lastX_ = x;
    lastY_ = y;
    if (!keysFree) return moved;
    const glm::vec3 f = forward();
    const glm::vec3 r = glm::normalize(glm::cross(f, glm::vec3(0, 1, 0)));
    glm::vec3 move(0.0f);
    if (glfwGetKey(w, GLFW_KEY_W) == GLFW_PRESS) move += f;
    if (glfwGetKey(w, GLFW_KEY_S) == GLFW_PRESS) move -= f;
    if (glfwGetKey(w, GLFW_KEY_D) == GLFW_PRESS) move += r;
    if (glfwGetKey(w, GLFW_KEY_A) == GLFW_PRESS) move -= r;
    if (glfwGetKey(w, GLFW_KEY_E) == GLFW_PRESS) move.y += 1.0f;
    if (glfwGetKey(w, GLFW_KEY_Q) == GLFW_PRESS) move.y -= 1.0f;
    if (glm::dot(move, move) > 0.0f) {
        const float boost = glfwGetKey(w, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ? 4.0f : 1.0f;
        position += glm::normalize(move) * speed * boost * dt;
        moved = true;
    }
    return moved;
}

}  // namespace svogi::app

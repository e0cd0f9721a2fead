#include "scene/Scene.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>

namespace svogi::scene {

const Light* Scene::sun() const {
    for (const auto& l : lights)
        if (l.type == LightType::Directional) return &l;
    return nullptr;
}

const Camera* Scene::findCamera(const std::string& name) const {
    for (const auto& c : cameras)
        if (c.name == name) return &c;
    return nullptr;
}

Light defaultSun(const Bounds&) {
    Light sun;
    sun.name = "default sun";
    sun.type = LightType::Directional;
    // Steep and slightly across the long axis, so that Sponza's atrium gets a sunlit floor patch and
    // sunlit walls that bounce light into the arcades.
    sun.direction = glm::normalize(glm::vec3(0.28f, -1.0f, 0.18f));
    sun.color = glm::vec3(1.0f, 0.96f, 0.9f);
    sun.intensity = 8.0f;
    return sun;
}

Camera defaultCamera(const Bounds& b) {
    Camera c;
    c.name = "default";
    const glm::vec3 size = b.size(), center = b.center();
    const bool alongX = size.x >= size.z;
    glm::vec3 eye = center, target = center;
    if (alongX) {
        eye.x = center.x + 0.38f * size.x;
        target.x = center.x - 0.2f * size.x;
    } else {
        eye.z = center.z + 0.38f * size.z;
        target.z = center.z - 0.2f * size.z;
    }
    eye.y = b.min.y + 0.2f * size.y;
    target.y = b.min.y + 0.3f * size.y;
    c.position = eye;
    const glm::mat4 view = glm::lookAt(eye, target, glm::vec3(0, 1, 0));
    c.orientation = glm::quat_cast(glm::mat3(glm::inverse(view)));
    c.yfov = glm::radians(60.0f);
    c.znear = std::max(0.01f, 0.001f * glm::length(size));
    return c;
}

}  // namespace svogi::scene

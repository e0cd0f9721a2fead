#include "scene/Scene.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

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
    const float azimuth = glm::radians(57.0f), elevation = glm::radians(70.0f);
    sun.direction = glm::vec3(std::cos(elevation) * std::sin(azimuth), -std::sin(elevation),
                              std::cos(elevation) * std::cos(azimuth));
    sun.color = glm::vec3(1.0f, 0.96f, 0.9f);
    sun.intensity = 14.0f;
    return sun;
}

bool needsDefaultSun(const Scene& scene) {
    if (!scene.lights.empty()) return false;
    return std::none_of(scene.materials.begin(), scene.materials.end(), [](const Material& m) {
        return m.emissiveStrength * std::max({m.emissiveFactor.x, m.emissiveFactor.y, m.emissiveFactor.z}) >
               0.0f;
    });
}

Camera defaultCamera(const Bounds& b) {
    Camera c;
    c.name = "default";
    const glm::vec3 size = b.size(), center = b.center();
    const bool alongX = size.x >= size.z;
    glm::vec3 eye = center, target = center;
    if (alongX) {
        eye.x = center.x + 0.3f * size.x;
        target.x = center.x - 0.2f * size.x;
    } else {
        eye.z = center.z + 0.3f * size.z;
        target.z = center.z - 0.2f * size.z;
    }
    eye.y = b.min.y + 0.225f * size.y;
    target.y = b.min.y + 0.34f * size.y;
    c.position = eye;
    const glm::mat4 view = glm::lookAt(eye, target, glm::vec3(0, 1, 0));
    c.orientation = glm::quat_cast(glm::mat3(glm::inverse(view)));
    c.yfov = glm::radians(60.0f);
    c.znear = std::max(0.01f, 0.001f * glm::length(size));
    return c;
}

}  // namespace svogi::scene

#include "octree/Octree.h"

#include <algorithm>
#include <cmath>

namespace svogi::octree {

Grid Grid::around(const scene::Bounds& b, int levels) {
    Grid g;
    g.levels = levels;
    const glm::vec3 size = b.size();
    const float extent = std::max({size.x, size.y, size.z, 1e-4f});
    g.side = extent * 1.02f;
    g.origin = b.center() - glm::vec3(0.5f * g.side);
    return g;
}

MemoryReport memoryReport(const OctreeStats& s, std::size_t workingBytes) {
    constexpr double MB = 1024.0 * 1024.0;
    MemoryReport m;
    const double res = std::ldexp(1.0, s.levels);
    // The dense texture holds the leaves' payload; a full octree's interior nodes also carry their records.
    m.denseTexture = res * res * res * kResidentBytesPerNode / MB;
    const double fullNodes = (std::pow(8.0, s.levels + 1) - 1.0) / 7.0,
                 fullInterior = (fullNodes - 1.0) / 8.0;
    m.fullOctree = (fullNodes * kResidentBytesPerNode + fullInterior * kTileRecordBytes) / MB;
    m.fragmentList = static_cast<double>(s.fragments) * kFragmentBytes / MB;
    const double interior = s.nodes > 0 ? static_cast<double>(s.nodes - 1) / 8.0 : 0.0;  // one tile each
    m.topMap = static_cast<double>(s.topMapEntries) * sizeof(std::uint32_t) / MB;
    m.svo =
        (static_cast<double>(s.nodes) * kResidentBytesPerNode + interior * kTileRecordBytes) / MB + m.topMap;
    m.working = static_cast<double>(workingBytes) / MB;
    return m;
}

float maxEmission(const scene::Scene& scene) {
    float m = 0.0f;
    for (const auto& mat : scene.materials) {
        const glm::vec3 e = mat.emissiveFactor * mat.emissiveStrength;
        m = std::max({m, e.x, e.y, e.z});
    }
    return m > 0.0f ? m : 1.0f;
}

double projectedArea(const scene::Scene& scene) {
    double area = 0.0;
    for (std::size_t t = 0; t < scene.triangleCount(); ++t) {
        const auto& v0 = scene.vertices[scene.indices[3 * t]];
        if (scene.materials[v0.material].alphaMode == scene::AlphaMode::Mask) continue;  // may be cut out
        const glm::dvec3 a(v0.position), b(scene.vertices[scene.indices[3 * t + 1]].position),
            c(scene.vertices[scene.indices[3 * t + 2]].position);
        const glm::dvec3 n = glm::abs(glm::cross(b - a, c - a));
        area += 0.5 * std::max({n.x, n.y, n.z});
    }
    return area;
}

bool emits(const scene::Scene& scene) {
    return std::any_of(scene.materials.begin(), scene.materials.end(), [](const scene::Material& m) {
        const glm::vec3 e = m.emissiveFactor * m.emissiveStrength;
        return std::max({e.x, e.y, e.z}) > 0.0f;
    });
}

}  // namespace svogi::octree

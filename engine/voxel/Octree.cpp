#include "voxel/Octree.h"

#include <algorithm>
#include <cmath>

namespace svogi::voxel {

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
    m.denseTexture = res * res * res * kResidentBytesPerNode / MB;
    m.fullOctree = (std::pow(8.0, s.levels + 1) - 1.0) / 7.0 * kResidentBytesPerNode / MB;
    m.fragmentList = static_cast<double>(s.fragments) * kFragmentBytes / MB;
    m.svo = static_cast<double>(s.nodes) * kResidentBytesPerNode / MB;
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

}  // namespace svogi::voxel

#include "cpu/Voxelizer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

namespace svogi::cpu {

namespace {

bool axisSeparates(const glm::dvec3& axis, const glm::dvec3& v0, const glm::dvec3& v1, const glm::dvec3& v2,
                   const glm::dvec3& h) {
    const double p0 = glm::dot(axis, v0), p1 = glm::dot(axis, v1), p2 = glm::dot(axis, v2);
    const double r = glm::dot(h, glm::abs(axis));
    return std::min({p0, p1, p2}) > r || std::max({p0, p1, p2}) < -r;
}

std::uint32_t roundedMean(std::uint64_t sum, std::uint64_t count) {
    return static_cast<std::uint32_t>((sum + count / 2) / count);
}

// GLSL packSnorm4x8: round(clamp(c, -1, 1) * 127) per byte.
std::uint32_t snorm4x8(const glm::vec4& v) {
    std::uint32_t out = 0;
    for (int i = 0; i < 4; ++i) {
        const int q = static_cast<int>(std::lround(std::clamp(v[i], -1.0f, 1.0f) * 127.0f));
        out |= (static_cast<std::uint32_t>(q) & 0xFFu) << (8 * i);
    }
    return out;
}

glm::vec4 unsnorm4x8(std::uint32_t p) {
    glm::vec4 v;
    for (int i = 0; i < 4; ++i)
        v[i] = std::clamp(static_cast<float>(static_cast<std::int8_t>((p >> (8 * i)) & 0xFF)) / 127.0f, -1.0f,
                          1.0f);
    return v;
}

std::uint32_t packRgb9e5(glm::vec3 c) {
    const float maxVal = 65408.0f;
    c = glm::clamp(c, glm::vec3(0.0f), glm::vec3(maxVal));
    const float m = std::max({c.x, c.y, c.z});
    if (m < 1e-9f) return 0;
    int e = std::max(-16, static_cast<int>(std::floor(std::log2(m)))) + 1;
    float scale = std::exp2(static_cast<float>(e - 9));
    if (std::floor(m / scale + 0.5f) >= 512.0f) {
        ++e;
        scale *= 2.0f;
    }
    const glm::uvec3 q(glm::floor(c / scale + 0.5f));
    return q.x | (q.y << 9) | (q.z << 18) | (static_cast<std::uint32_t>(e + 15) << 27);
}

struct LeafSums {
    std::uint64_t albedo[4] = {0, 0, 0, 0};
    std::int64_t normal[3] = {0, 0, 0};
    std::uint64_t emission[3] = {0, 0, 0};
    std::uint64_t count = 0;
};

}  // namespace

bool triangleOverlapsBox(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                         const glm::dvec3& centre, const glm::dvec3& h) {
    const glm::dvec3 v0 = a - centre, v1 = b - centre, v2 = c - centre;
    for (int k = 0; k < 3; ++k)
        if (std::min({v0[k], v1[k], v2[k]}) > h[k] || std::max({v0[k], v1[k], v2[k]}) < -h[k]) return false;
    const glm::dvec3 e0 = v1 - v0, e1 = v2 - v1, e2 = v0 - v2;
    const glm::dvec3 n = glm::cross(e0, e1);
    if (std::abs(glm::dot(n, v0)) > glm::dot(h, glm::abs(n))) return false;
    for (const glm::dvec3& e : {e0, e1, e2}) {
        if (axisSeparates({0.0, -e.z, e.y}, v0, v1, v2, h)) return false;
        if (axisSeparates({e.z, 0.0, -e.x}, v0, v1, v2, h)) return false;
        if (axisSeparates({-e.y, e.x, 0.0}, v0, v1, v2, h)) return false;
    }
    return true;
}

std::unordered_set<std::uint64_t> exactVoxels(const scene::Scene& s, const octree::Grid& grid,
                                              bool skipMasked, double halfSize) {
    std::unordered_set<std::uint64_t> out;
    const double res = grid.resolution();
    auto toGrid = [&](const glm::vec3& p) {
        return (glm::dvec3(p) - glm::dvec3(grid.origin)) / static_cast<double>(grid.side) * res;
    };
    const glm::dvec3 h(halfSize);
    const double reach = halfSize - 0.5;  // past the voxel's own bounds
    for (std::size_t t = 0; t < s.triangleCount(); ++t) {
        const auto& v0 = s.vertices[s.indices[3 * t]];
        if (skipMasked && s.materials[v0.material].alphaMode == scene::AlphaMode::Mask) continue;
        const glm::dvec3 a = toGrid(v0.position), b = toGrid(s.vertices[s.indices[3 * t + 1]].position),
                         c = toGrid(s.vertices[s.indices[3 * t + 2]].position);
        if (glm::length(glm::cross(b - a, c - a)) == 0.0) continue;  // degenerate: the GPU draws nothing
        const glm::dvec3 lo =
            glm::max(glm::floor(glm::min(a, glm::min(b, c)) - std::max(reach, 0.0) - 1.0), glm::dvec3(0.0));
        const glm::dvec3 hi =
            glm::min(glm::floor(glm::max(a, glm::max(b, c)) + std::max(reach, 0.0)), glm::dvec3(res - 1));
        for (double z = lo.z; z <= hi.z; ++z)
            for (double y = lo.y; y <= hi.y; ++y)
                for (double x = lo.x; x <= hi.x; ++x)
                    if (triangleOverlapsBox(a, b, c, glm::dvec3(x, y, z) + 0.5, h))
                        out.insert(octree::OctreeSnapshot::key(glm::uvec3(x, y, z)));
    }
    return out;
}

glm::uvec3 leafAxisOpacity(std::uint32_t opacity, std::uint32_t packedNormal) {
    const auto component = [&](int i) {
        return static_cast<int>(static_cast<std::int8_t>((packedNormal >> (8 * i)) & 0xFF));
    };
    const glm::uvec3 m(std::abs(component(0)), std::abs(component(1)), std::abs(component(2)));
    const std::uint32_t top = std::max({m.x, m.y, m.z});
    if (top == 0) return glm::uvec3(opacity);
    const glm::uvec3 share = m * 255u / top;
    std::uint32_t agreement = static_cast<std::uint32_t>(std::clamp(component(3), 0, 127));
    const glm::uvec3 p = 255u - ((255u - share) * agreement + 63u) / 127u;
    return (opacity * p + 127u) / 255u;
}

octree::OctreeSnapshot referenceOctree(const std::vector<gpu::VoxelFragment>& fragments, int levels,
                                       float maxEmission, bool planarLeaves) {
    octree::OctreeSnapshot s;
    s.levels = levels;
    s.nodes.resize(static_cast<std::size_t>(levels) + 1);
    std::map<std::uint64_t, LeafSums> leaves;
    for (const auto& f : fragments) {
        const glm::uvec3 p = gpu::fragmentPosition(f);
        LeafSums& l = leaves[octree::OctreeSnapshot::key(p)];
        for (int c = 0; c < 4; ++c) l.albedo[c] += (f.albedo >> (8 * c)) & 0xFF;
        for (int c = 0; c < 3; ++c) l.normal[c] += static_cast<std::int8_t>((f.normal >> (8 * c)) & 0xFF);
        for (int c = 0; c < 3; ++c) l.emission[c] += (f.emission >> (10 * c)) & 1023;
        ++l.count;
    }
    auto& leafLevel = s.nodes[static_cast<std::size_t>(levels)];
    for (const auto& [key, l] : leaves) {
        octree::NodeValue v;
        const glm::vec3 n = glm::vec3(static_cast<float>(l.normal[0]), static_cast<float>(l.normal[1]),
                                      static_cast<float>(l.normal[2])) /
                            (static_cast<float>(l.count) * static_cast<float>(gpu::kNormalQuant));
        const float len = glm::length(n);
        const std::uint32_t a[4] = {
            roundedMean(l.albedo[0], l.count), roundedMean(l.albedo[1], l.count),
            roundedMean(l.albedo[2], l.count),
            gpu::leafCoverage(static_cast<std::uint32_t>(l.albedo[3]), static_cast<std::uint32_t>(l.count),
                              std::min(len, 1.0f))};
        v.albedo = a[0] | (a[1] << 8) | (a[2] << 16) | (a[3] << 24);
        const bool emits = (l.emission[0] | l.emission[1] | l.emission[2]) != 0;
        const float agreement = gpu::storedLeafAgreement(
            std::min(len, 1.0f), planarLeaves ? gpu::kLeafModelPlanar : gpu::kLeafModelBlended, emits);
        v.normal = snorm4x8(glm::vec4(len > 0.0f ? n / len : glm::vec3(0.0f), agreement));
        const glm::vec3 e = glm::vec3(static_cast<float>(l.emission[0]), static_cast<float>(l.emission[1]),
                                      static_cast<float>(l.emission[2])) /
                            (static_cast<float>(l.count) * static_cast<float>(gpu::kEmissionQuant));
        v.emission = packRgb9e5(e * maxEmission);
        v.opacity = a[3];
        if (v.albedo != 0 || v.opacity != 0) leafLevel[key] = v;
    }
    // Occupied nodes per level (a node is subdivided when any fragment lies below it).
    std::vector<std::unordered_set<std::uint64_t>> occupied(static_cast<std::size_t>(levels) + 1);
    for (const auto& [key, l] : leaves) occupied[static_cast<std::size_t>(levels)].insert(key);
    for (int k = levels - 1; k >= 0; --k)
        for (std::uint64_t key : occupied[static_cast<std::size_t>(k) + 1]) {
            const glm::uvec3 p = octree::OctreeSnapshot::position(key) >> 1u;
            occupied[static_cast<std::size_t>(k)].insert(octree::OctreeSnapshot::key(p));
        }
    s.nodesPerLevel.assign(static_cast<std::size_t>(levels) + 1, 0);
    s.nodesPerLevel[0] = 1;
    for (int k = 0; k < levels; ++k)
        s.nodesPerLevel[static_cast<std::size_t>(k) + 1] = 8 * occupied[static_cast<std::size_t>(k)].size();
    // Mipmap with the GPU's integer rules.
    for (int k = levels - 1; k >= 0; --k) {
        const auto& below = s.nodes[static_cast<std::size_t>(k) + 1];
        for (std::uint64_t key : occupied[static_cast<std::size_t>(k)]) {
            const glm::uvec3 p = octree::OctreeSnapshot::position(key);
            const bool childrenAreLeaves = k + 1 == levels;
            glm::uvec3 o[8];
            std::uint32_t normals[8], albedos[8], weights[8];
            for (std::uint32_t c = 0; c < 8; ++c) {
                const glm::uvec3 cp = 2u * p + glm::uvec3(c & 1, (c >> 1) & 1, c >> 2);
                auto it = below.find(octree::OctreeSnapshot::key(cp));
                o[c] = glm::uvec3(0);
                normals[c] = albedos[c] = weights[c] = 0;
                if (it == below.end()) continue;
                const auto& cv = it->second;
                if (childrenAreLeaves)
                    o[c] = leafAxisOpacity(cv.opacity, cv.normal);
                else if (!cv.interior)
                    o[c] = glm::uvec3(cv.opacity);
                else
                    o[c] = glm::uvec3(cv.opacityXYZ & 0xFF, (cv.opacityXYZ >> 8) & 0xFF,
                                      (cv.opacityXYZ >> 16) & 0xFF);
                weights[c] = cv.opacity;
                normals[c] = cv.normal;
                albedos[c] = cv.albedo;
            }
            // Directional opacity: front to back through each column of two children, mean of 4 columns.
            glm::vec3 dir(0.0f);
            for (std::uint32_t c = 0; c < 8; ++c)
                for (int axis = 0; axis < 3; ++axis) {
                    const std::uint32_t bit = 1u << axis;
                    if (c & bit) continue;
                    const float a0 = static_cast<float>(o[c][axis]) / 255.0f;
                    const float a1 = static_cast<float>(o[c | bit][axis]) / 255.0f;
                    dir[axis] += 1.0f - (1.0f - a0) * (1.0f - a1);
                }
            glm::uvec3 dq(dir / 4.0f * 255.0f + 0.5f);
            auto iso = [](glm::uvec3 v) { return (v.x + v.y + v.z + 1) / 3; };
            std::uint32_t opacitySum = 0;
            glm::uvec3 albedoSum(0);
            glm::vec3 normalSum(0.0f);
            for (std::uint32_t c = 0; c < 8; ++c) {
                const std::uint32_t w = weights[c];
                if (w == 0) continue;
                const std::uint32_t a = albedos[c];
                albedoSum += w * glm::uvec3(a & 0xFF, (a >> 8) & 0xFF, (a >> 16) & 0xFF);
                normalSum += static_cast<float>(w) * glm::vec3(unsnorm4x8(normals[c]));
                opacitySum += w;
            }
            if (opacitySum > 0) dq = glm::max(dq, glm::uvec3(1));
            // Per face: the near layer of children holds most of its alpha (shared/interop.h).
            std::uint32_t nearBits = 0;
            for (std::uint32_t face = 0; face < 6; ++face) {
                const std::uint32_t axis = face / 2, bit = 1u << axis;
                const bool positive = (face & 1) == 0;
                std::uint32_t nearSum = 0;
                for (std::uint32_t c = 0; c < 8; ++c)
                    if (((c & bit) == 0) == positive) nearSum += o[c][axis];
                if (dq[axis] > 0 && 100 * nearSum >= 4 * gpu::kNearLayerPercent * dq[axis])
                    nearBits |= 1u << face;
            }
            octree::NodeValue v;
            v.interior = true;
            const std::uint32_t isoOpacity = iso(dq);
            v.opacity = isoOpacity;
            v.opacityXYZ = dq.x | (dq.y << 8) | (dq.z << 16) | (nearBits << gpu::kNearLayerShift);
            const glm::uvec3 albedo = opacitySum ? (albedoSum + opacitySum / 2) / opacitySum : glm::uvec3(0);
            v.albedo = albedo.x | (albedo.y << 8) | (albedo.z << 16) | (isoOpacity << 24);
            const float len = glm::length(normalSum);
            v.normal =
                snorm4x8(glm::vec4(len > 0.0f ? normalSum / len : glm::vec3(0.0f),
                                   opacitySum ? std::min(len / static_cast<float>(opacitySum), 1.0f) : 0.0f));
            s.nodes[static_cast<std::size_t>(k)][key] = v;
        }
    }
    return s;
}

}  // namespace svogi::cpu

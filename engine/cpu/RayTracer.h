#pragma once
// A CPU ray tracer over the scene's triangles (BVH, closest hit and any hit), the reference that GPU
// images are measured against: direct-diffuse and one-bounce indirect-diffuse radiance per pixel centre,
// exactly as assets/scenes/README.md defines them.
#include <glm/glm.hpp>

#include <cstdint>
#include <optional>
#include <vector>

#include "cpu/Image.h"
#include "scene/Scene.h"

namespace svogi::cpu {

struct Hit {
    float t = 0.0f;
    std::uint32_t triangle = 0;
    float u = 0.0f, v = 0.0f;  // barycentrics of vertices 1 and 2
};

class RayTracer {
  public:
    explicit RayTracer(const scene::Scene& scene);

    bool closestHit(const glm::vec3& origin, const glm::vec3& dir, float tMax, Hit& hit) const;
    bool occluded(const glm::vec3& origin, const glm::vec3& dir, float tMax) const;

    // Surface data at a hit: position, geometric normal facing the ray, albedo (base colour factor times
    // texture), emission.
    struct Surface {
        glm::vec3 position, normal, albedo, emission;
    };
    Surface surface(const Hit& hit, const glm::vec3& rayDir) const;

    // direct-diffuse radiance leaving `s` (emission + albedo/pi * sum of shadowed irradiance).
    glm::vec3 directDiffuse(const Surface& s) const;

    const scene::Scene& scene() const { return scene_; }

  private:
    struct Node {
        glm::vec3 min, max;
        std::uint32_t left = 0, count = 0;  // leaf: first triangle index into order_, count > 0
    };
    void build(std::uint32_t node, std::uint32_t first, std::uint32_t count, int depth);
    template <bool AnyHit>
    bool traverse(const glm::vec3& o, const glm::vec3& d, float tMax, Hit* hit) const;

    const scene::Scene& scene_;
    std::vector<Node> nodes_;
    std::vector<std::uint32_t> order_;
    std::vector<glm::vec3> centroids_;
};

struct ReferenceCamera {
    glm::vec3 position;
    glm::vec3 forward, up, right;
    float tanHalfFov, aspect;
    static ReferenceCamera from(const scene::Camera& c, int width, int height);
    glm::vec3 rayThroughPixelCentre(int x, int y, int width, int height) const;  // row 0 at the top
};

struct ReferenceSettings {
    int indirectSamples = 256;  // cosine-weighted hemisphere samples per pixel for indirect-diffuse
    std::uint32_t seed = 1;
};

ImageF renderDirectDiffuse(const RayTracer& rt, const ReferenceCamera& cam, int width, int height);
ImageF renderIndirectDiffuse(const RayTracer& rt, const ReferenceCamera& cam, int width, int height,
                             const ReferenceSettings& settings);

// The ideal cone tracer: indirect-diffuse where each cone contributes its exact mean radiance (Monte Carlo
// over directions uniform inside it), the error floor of a cone set under any voxel estimate. `cones` as
// gi::GiPass::coneSet makes them: axis in the tangent frame (z along the normal), cosine-weighted share in w.
// The tangent frame is the cone tracer's (shaders/gi/cone_trace.comp).
ImageF renderIdealConeIndirect(const RayTracer& rt, const ReferenceCamera& cam, int width, int height,
                               const std::vector<glm::vec4>& cones, float aperture, int samplesPerCone,
                               std::uint32_t seed = 1);

// The same split into parts: image k holds the light of the cones i with partOf[i] == k (parts 0 .. the
// largest; svogi_suite ideal-rings: the rings of the set). They add up to renderIdealConeIndirect's image.
std::vector<ImageF> renderIdealConeIndirectParts(const RayTracer& rt, const ReferenceCamera& cam, int width,
                                                 int height, const std::vector<glm::vec4>& cones,
                                                 const std::vector<int>& partOf, float aperture,
                                                 int samplesPerCone, std::uint32_t seed = 1);

// The same for one pixel (row 0 at the top), cone by cone: each cone's exact mean radiance, and the surface's
// albedo (indirect diffuse = albedo / pi x the sum of weight x radiance); nothing where the pixel holds no
// surface. The same random numbers as that pixel of renderIdealConeIndirect, so the same figures.
struct IdealCones {
    glm::vec3 albedo{0.0f};
    int samplesPerCone = 0;
    std::vector<glm::dvec3> sums;  // per cone, in the order of `cones`: the sum of its samples' radiance
    glm::dvec3 radiance(size_t cone) const { return sums[cone] / static_cast<double>(samplesPerCone); }
};
std::optional<IdealCones> idealConesAtPixel(const RayTracer& rt, const ReferenceCamera& cam, int x, int y,
                                            int width, int height, const std::vector<glm::vec4>& cones,
                                            float aperture, int samplesPerCone, std::uint32_t seed = 1);

}  // namespace svogi::cpu

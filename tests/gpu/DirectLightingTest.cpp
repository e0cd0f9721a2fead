// Offscreen renders on llvmpipe checked against physics: the direct-diffuse view of cornell-sun equals the
// CPU reference (albedo/pi * E * cos theta where the sun reaches, 0 where it does not), and alpha-masked
// geometry is cut out both in the image and in the shadow map.
#include <gtest/gtest.h>

#include <cmath>

#include "cpu/RayTracer.h"
#include "support/GltfWriter.h"
#include "support/GpuTest.h"

using namespace svogi;

namespace {
const std::filesystem::path kScenes = std::filesystem::path(SVOGI_SOURCE_DIR) / "assets/scenes";
float luminance(const float* p) {
    return 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2];
}
}  // namespace

class DirectLighting : public test::GpuTest {};

TEST_F(DirectLighting, CornellSunMatchesAnalyticSunlightAndShadow) {
    const scene::Scene s = scene::loadScene(kScenes / "cornell-sun.gltf");
    frame::Renderer r(test::glContext().info(), s);
    const scene::Camera& cam = *s.findCamera("front");
    const int N = 128;
    const auto gpu = test::renderView(r, cam, N, N, "direct-diffuse");
    cpu::RayTracer rt(s);
    const auto rc = cpu::ReferenceCamera::from(cam, N, N);
    const cpu::ImageF ref = cpu::renderDirectDiffuse(rt, rc, N, N);

    // Interior pixels only: the reference is the same over the 5x5 neighbourhood (no shadow or geometry edge,
    // where a shadow map's texels and PCF legitimately blur).
    int lit = 0, litFloor = 0, shadowed = 0;
    double worstLit = 0.0, worstShadow = 0.0;
    for (int y = 2; y < N - 2; ++y)
        for (int x = 2; x < N - 2; ++x) {
            const float c = luminance(ref.at(x, y));
            bool uniform = true;
            for (int dy = -2; dy <= 2 && uniform; ++dy)
                for (int dx = -2; dx <= 2 && uniform; ++dx) {
                    const float o = luminance(ref.at(x + dx, y + dy));
                    uniform = std::abs(o - c) <= 0.01f * std::max(c, 1e-3f) || (c == 0.0f && o == 0.0f);
                }
            if (!uniform) continue;
            cpu::Hit h;
            const glm::vec3 d = rc.rayThroughPixelCentre(x, y, N, N);
            if (!rt.closestHit(rc.position, d, 1e30f, h)) continue;
            const float g = luminance(gpu.hdr.at(x, y));
            if (c > 0.0f) {
                ++lit;
                if (rt.surface(h, d).normal.y > 0.9f) ++litFloor;  // reported only
                for (int k = 0; k < 3; ++k) {
                    const double rel = std::abs(gpu.hdr.at(x, y)[k] - ref.at(x, y)[k]) / ref.at(x, y)[k];
                    worstLit = std::max(worstLit, rel);
                    EXPECT_LE(rel, 0.02) << "lit pixel " << x << "," << y << " channel " << k << ": gpu "
                                         << gpu.hdr.at(x, y)[k] << " ref " << ref.at(x, y)[k];
                }
            } else {
                ++shadowed;
                worstShadow = std::max(worstShadow, static_cast<double>(g));
                EXPECT_LE(g, 1e-4f) << "shadowed pixel " << x << "," << y << " is " << g;
            }
        }
    std::printf(
        "cornell-sun direct-diffuse: %d lit interior pixels (%d on the floor), worst relative error %.4f; "
        "%d shadowed, brightest %.2e\n",
        lit, litFloor, worstLit, shadowed, worstShadow);
    // From `front` the sun patch falls mostly on the blocks' faces and the red wall; only a few floor pixels
    // are sunlit and none of them is 2 px from an edge, so the check covers every sunlit surface.
    EXPECT_GT(lit, 300) << "the sunlit patches must be in view";
    EXPECT_GT(shadowed, 2000);
}

// The light injected into the leaves (the voxels view coloured by radiance) is the direct light of the
// surfaces they hold: seen from the camera it carries the direct-diffuse image's energy (the boxes stand a
// little proud of the surfaces, hence the margin), it is lit where the image is lit and dark in its shadow.
TEST_F(DirectLighting, InjectedLeafRadianceCarriesTheDirectLight) {
    const scene::Scene s = scene::loadScene(kScenes / "cornell-sun.gltf");
    frame::Renderer r(test::glContext().info(), s);
    r.octree().settings.levels = 7;
    r.voxelDebug().settings.color = voxel::DebugColor::Radiance;
    const scene::Camera& cam = *s.findCamera("front");
    const int N = 128;
    const auto direct = test::renderView(r, cam, N, N, "direct-diffuse").hdr;
    const auto leaves = test::renderView(r, cam, N, N, "voxels").hdr;
    const double ratio = cpu::meanValue(leaves) / cpu::meanValue(direct);
    std::printf("cornell-sun at 128^3: leaf radiance seen from the camera / direct-diffuse = %.3f\n", ratio);
    EXPECT_NEAR(ratio, 1.0, 0.15);
    // Pixels deep inside the sunlit patch and deep in shadow (the same over a 7x7 neighbourhood).
    int lit = 0, dark = 0, litOk = 0, darkOk = 0;
    for (int y = 3; y < N - 3; ++y)
        for (int x = 3; x < N - 3; ++x) {
            float lo = 1e30f, hi = 0.0f;
            for (int dy = -3; dy <= 3; ++dy)
                for (int dx = -3; dx <= 3; ++dx) {
                    lo = std::min(lo, luminance(direct.at(x + dx, y + dy)));
                    hi = std::max(hi, luminance(direct.at(x + dx, y + dy)));
                }
            const float v = luminance(leaves.at(x, y));
            if (lo > 0.05f && hi < 1.2f * lo) {
                ++lit;
                litOk += std::abs(v / luminance(direct.at(x, y)) - 1.0f) < 0.25f;
            } else if (hi == 0.0f) {
                ++dark;
                darkOk += v < 0.02f;
            }
        }
    ASSERT_GT(lit, 50);
    ASSERT_GT(dark, 1000);
    EXPECT_GT(litOk, 0.9 * lit) << litOk << " of " << lit << " sunlit pixels";
    EXPECT_GT(darkOk, 0.98 * dark) << darkOk << " of " << dark << " shadowed pixels";
}

TEST_F(DirectLighting, AlphaMaskCutsHolesInImageAndShadow) {
    // A 1x1 m masked checkerboard quad (2x2 cells, two transparent) at y = 1 above a white floor, a sun
    // straight down, a camera looking obliquely so that it sees the floor through the holes and beside the
    // quad.
    const auto dir = test::testOutputDir("alpha-mask");
    test::writeCheckerPng(dir / "checker.png", 64, 2, {230, 40, 30});
    test::GltfWriter w;
    const float albedo = 0.8f;
    test::TestMaterial floorMat;
    floorMat.baseColor = glm::vec4(albedo, albedo, albedo, 1.0f);
    const int floorId = w.addMaterial(floorMat);
    test::TestMaterial maskMat;
    maskMat.baseColor = glm::vec4(1.0f);
    maskMat.baseColorImage = "checker.png";
    maskMat.alphaMask = true;
    maskMat.doubleSided = true;
    const int maskId = w.addMaterial(maskMat);
    w.addQuad({-2, 0, 2}, {2, 0, 2}, {2, 0, -2}, {-2, 0, -2}, floorId);
    w.addQuad({-0.5f, 1, 0.5f}, {0.5f, 1, 0.5f}, {0.5f, 1, -0.5f}, {-0.5f, 1, -0.5f}, maskId);
    const float E = 3.0f;
    w.addSun({0, -1, 0}, E);
    const glm::vec3 eye(0.0f, 2.6f, 1.6f);
    w.addCamera("view", eye, {0, 0.3f, 0}, 1.0f);
    const scene::Scene s = scene::loadScene(w.write(dir, "masked-quad"));
    frame::Renderer r(test::glContext().info(), s);
    const scene::Camera& cam = *s.findCamera("view");
    const int N = 128;
    const auto direct = test::renderView(r, cam, N, N, "direct-diffuse");
    const auto albedoView = test::renderView(r, cam, N, N, "albedo");
    const auto rc = cpu::ReferenceCamera::from(cam, N, N);

    // Texture v runs from the quad's corner a (-0.5, 0.5) towards d (-0.5, -0.5); cell (i, j) is solid when
    // i + j is even (writeCheckerPng), in texel rows counted from the top of the image = v = 0.
    auto solidAt = [](float x, float z, float margin) -> int {  // 1 solid, 0 hole, -1 near an edge / outside
        const float u = x + 0.5f, v = 0.5f - z;
        if (u < margin || u > 1 - margin || v < margin || v > 1 - margin) return -1;
        if (std::abs(u - 0.5f) < margin || std::abs(v - 0.5f) < margin) return -1;
        return ((u < 0.5f ? 0 : 1) + (v < 0.5f ? 0 : 1)) % 2 == 0 ? 1 : 0;
    };
    int quadSolid = 0, seenThroughHole = 0, floorLitUnderHole = 0, floorShadowed = 0;
    for (int y = 0; y < N; ++y)
        for (int x = 0; x < N; ++x) {
            const glm::vec3 d = rc.rayThroughPixelCentre(x, y, N, N);
            if (d.y >= 0.0f) continue;
            const float tq = (1.0f - eye.y) / d.y;
            const glm::vec3 pq = eye + tq * d;
            const int cell = solidAt(pq.x, pq.z, 0.06f);
            const float* a = albedoView.hdr.at(x, y);
            const float* L = direct.hdr.at(x, y);
            if (cell == 1) {
                ++quadSolid;
                EXPECT_GT(a[0], 3.0f * a[1]) << "solid cell must show the red quad at " << x << "," << y;
                continue;
            }
            if (cell == -1 && std::abs(pq.x) < 0.56f && std::abs(pq.z) < 0.56f) continue;  // cell borders
            const float tf = -eye.y / d.y;
            const glm::vec3 pf = eye + tf * d;
            if (std::abs(pf.x) > 1.9f || std::abs(pf.z) > 1.9f) continue;
            if (cell == 0) {
                ++seenThroughHole;
                EXPECT_NEAR(a[1], albedo, 0.02f) << "a hole must show the white floor at " << x << "," << y;
            }
            const int above = solidAt(pf.x, pf.z, 0.06f);  // sun straight down: the floor under a cell
            const bool underQuad = std::abs(pf.x) < 0.56f && std::abs(pf.z) < 0.56f;
            if (underQuad && above == -1) continue;
            if (above == 1) {
                ++floorShadowed;
                EXPECT_LE(L[1], 1e-4f) << "floor under a solid cell must be in shadow at " << x << "," << y;
            } else if (underQuad && above == 0) {
                ++floorLitUnderHole;
                EXPECT_NEAR(L[1], albedo / 3.14159265f * E, 0.02f * albedo / 3.14159265f * E)
                    << "sunlight must pass the hole at " << x << "," << y;
            }
        }
    std::printf(
        "alpha mask: %d solid quad pixels, %d seen through holes, %d floor pixels lit through holes, "
        "%d in the cells' shadows\n",
        quadSolid, seenThroughHole, floorLitUnderHole, floorShadowed);
    EXPECT_GT(quadSolid, 100);
    EXPECT_GT(seenThroughHole, 50);
    EXPECT_GT(floorLitUnderHole, 50);
    EXPECT_GT(floorShadowed, 50);
}

TEST_F(DirectLighting, PointAndSpotLightsMatchTheReference) {
    // A floor under a point light and a spot light, nothing in between: the direct-diffuse view must equal
    // albedo/pi * I cos(theta) / d^2 (with the spot's KHR_lights_punctual cone falloff) at every pixel.
    test::GltfWriter w;
    test::TestMaterial floorMat;
    floorMat.baseColor = glm::vec4(0.8f, 0.7f, 0.6f, 1.0f);
    const int m = w.addMaterial(floorMat);
    w.addQuad({-2, 0, 2}, {2, 0, 2}, {2, 0, -2}, {-2, 0, -2}, m);
    w.addPointLight({0.6f, 1.2f, 0.4f}, 3.0f);
    w.addSpotLight({-0.8f, 1.6f, -0.5f}, {0.1f, -1.0f, 0.05f}, 6.0f, 0.25f, 0.5f);
    w.addCamera("top", {0.0f, 4.0f, 0.01f}, {0, 0, 0}, 0.9f);
    const scene::Scene s = scene::loadScene(w.write(test::testOutputDir("punctual"), "floor-lights"));
    ASSERT_EQ(s.lights.size(), 2u);
    frame::Renderer r(test::glContext().info(), s);
    const scene::Camera& cam = *s.findCamera("top");
    const int N = 96;
    const auto gpu = test::renderView(r, cam, N, N, "direct-diffuse");
    cpu::RayTracer rt(s);
    const cpu::ImageF ref = cpu::renderDirectDiffuse(rt, cpu::ReferenceCamera::from(cam, N, N), N, N);
    double worst = 0.0;
    int checked = 0;
    for (int y = 0; y < N; ++y)
        for (int x = 0; x < N; ++x)
            for (int k = 0; k < 3; ++k) {
                const float g = gpu.hdr.at(x, y)[k], c = ref.at(x, y)[k];
                if (c > 0.02f) {
                    worst = std::max(worst, std::abs(g - c) / static_cast<double>(c));
                    ++checked;
                    EXPECT_NEAR(g, c, 0.02f * c) << x << "," << y;
                } else {
                    EXPECT_NEAR(g, c, 0.002f) << x << "," << y;  // the spot's penumbra edge and beyond
                }
            }
    std::printf("point + spot: %d channel values checked, worst relative error %.4f\n", checked, worst);
    EXPECT_GT(checked, 3 * N * N / 2);
}

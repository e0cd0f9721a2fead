// The CPU reference renderer itself: analytic cases it must get exactly (or within Monte-Carlo noise).
#include <gtest/gtest.h>

#include "cpu/RayTracer.h"
#include "support/GltfWriter.h"

using namespace svogi;

TEST(RayTracer, SunlitFloorIsAlbedoOverPiTimesECosTheta) {
    test::GltfWriter w;
    test::TestMaterial white;
    white.baseColor = glm::vec4(0.5f, 0.6f, 0.7f, 1.0f);
    const int m = w.addMaterial(white);
    w.addQuad({-1, 0, 1}, {1, 0, 1}, {1, 0, -1}, {-1, 0, -1}, m);
    const glm::vec3 sunDir = glm::normalize(glm::vec3(0.3f, -1.0f, 0.2f));
    w.addSun(sunDir, 4.0f);
    w.addCamera("top", {0, 2, 0.001f}, {0, 0, 0}, 0.5f);
    const scene::Scene s = scene::loadScene(w.write(test::testOutputDir("raytracer"), "floor"));
    cpu::RayTracer rt(s);
    const auto cam = cpu::ReferenceCamera::from(*s.findCamera("top"), 16, 16);
    const cpu::ImageF img = cpu::renderDirectDiffuse(rt, cam, 16, 16);
    const float cosTheta = -sunDir.y;
    const float* p = img.at(8, 8);
    EXPECT_NEAR(p[0], 0.5f / 3.14159265f * 4.0f * cosTheta, 1e-4f);
    EXPECT_NEAR(p[2], 0.7f / 3.14159265f * 4.0f * cosTheta, 1e-4f);
}

namespace {
// A floor of albedo 0.5 inside a closed box of black walls emitting radiance 2, seen from above.
scene::Scene emissiveSkyBox() {
    test::GltfWriter w;
    test::TestMaterial floorMat;
    floorMat.baseColor = glm::vec4(0.5f);
    const int f = w.addMaterial(floorMat);
    test::TestMaterial sky;
    sky.baseColor = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    sky.emissive = glm::vec3(1.0f);
    sky.emissiveStrength = 2.0f;
    const int e = w.addMaterial(sky);
    w.addQuad({-1, 0, 1}, {1, 0, 1}, {1, 0, -1}, {-1, 0, -1}, f);
    const float h = 50.0f;
    w.addQuad({-h, h, -h}, {h, h, -h}, {h, h, h}, {-h, h, h}, e);  // ceiling
    w.addQuad({-h, -0.01f, h}, {h, -0.01f, h}, {h, h, h}, {-h, h, h}, e);
    w.addQuad({h, -0.01f, -h}, {-h, -0.01f, -h}, {-h, h, -h}, {h, h, -h}, e);
    w.addQuad({-h, -0.01f, -h}, {-h, -0.01f, h}, {-h, h, h}, {-h, h, -h}, e);
    w.addQuad({h, -0.01f, h}, {h, -0.01f, -h}, {h, h, -h}, {h, h, h}, e);
    w.addCamera("top", {0, 2, 0.001f}, {0, 0, 0}, 0.3f);
    return scene::loadScene(w.write(test::testOutputDir("raytracer"), "sky"));
}
}  // namespace

TEST(RayTracer, IndirectUnderUniformEmissiveSkyIsAlbedoTimesRadiance) {
    // The floor's one-bounce indirect diffuse is albedo * Le (the hemisphere integral of Le cos / pi), up to
    // sampling noise.
    const scene::Scene s = emissiveSkyBox();
    cpu::RayTracer rt(s);
    const auto cam = cpu::ReferenceCamera::from(*s.findCamera("top"), 4, 4);
    const cpu::ImageF img = cpu::renderIndirectDiffuse(rt, cam, 4, 4, {1024, 7});
    EXPECT_NEAR(img.at(2, 2)[0], 0.5f * 2.0f, 0.02f);
}

TEST(RayTracer, IdealConesSeeTheirExactMeanRadiance) {
    // One cone along the normal with the whole cosine weight sees the sky everywhere: albedo * Le. One lying
    // on the horizon has half its directions under the floor, which see nothing: half of that.
    const scene::Scene s = emissiveSkyBox();
    cpu::RayTracer rt(s);
    const auto cam = cpu::ReferenceCamera::from(*s.findCamera("top"), 4, 4);
    const float pi = 3.14159265f;
    const cpu::ImageF up = cpu::renderIdealConeIndirect(rt, cam, 4, 4, {{0, 0, 1, pi}}, 1.0f, 256);
    EXPECT_NEAR(up.at(2, 2)[0], 1.0f, 1e-4f);
    const cpu::ImageF side = cpu::renderIdealConeIndirect(rt, cam, 4, 4, {{1, 0, 0, pi}}, 1.0f, 4096);
    EXPECT_NEAR(side.at(2, 2)[0], 0.5f, 0.03f);
}

// One pixel cone by cone (svogi render --probe-ideal): each cone's mean radiance, whose weighted sum is that
// pixel of the image, bit for bit (the same random numbers); the sky box's radiance 2 for the cone along the
// normal, half of it for the one on the horizon; nothing where the pixel holds no surface.
TEST(RayTracer, IdealConesAtAPixelAreThatPixelsCones) {
    const scene::Scene s = emissiveSkyBox();
    cpu::RayTracer rt(s);
    const auto cam = cpu::ReferenceCamera::from(*s.findCamera("top"), 4, 4);
    const float pi = 3.14159265f;
    const std::vector<glm::vec4> cones{{0, 0, 1, 0.5f * pi}, {1, 0, 0, 0.5f * pi}};
    const cpu::ImageF img = cpu::renderIdealConeIndirect(rt, cam, 4, 4, cones, 1.0f, 1024);
    const auto at = cpu::idealConesAtPixel(rt, cam, 2, 2, 4, 4, cones, 1.0f, 1024);
    ASSERT_TRUE(at.has_value());
    ASSERT_EQ(at->sums.size(), 2u);
    EXPECT_NEAR(at->radiance(0).x, 2.0, 1e-4);
    EXPECT_NEAR(at->radiance(1).x, 1.0, 0.06);
    glm::dvec3 irradiance(0.0);
    for (size_t i = 0; i < cones.size(); ++i)
        irradiance += static_cast<double>(cones[i].w) * at->sums[i] / 1024.0;
    EXPECT_EQ(img.at(2, 2)[0], (at->albedo / pi * glm::vec3(irradiance)).x);
    // A camera above the box (50 m high) looking level along -z: its ray meets nothing.
    scene::Camera away = *s.findCamera("top");
    away.position = glm::vec3(0, 200, 0);
    away.orientation = glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
    EXPECT_FALSE(
        cpu::idealConesAtPixel(rt, cpu::ReferenceCamera::from(away, 4, 4), 2, 2, 4, 4, cones, 1.0f, 16));
}

// The area strategy picks points on sub-triangles by their shadowed direct light and by which side faces the
// camera's surfaces (engine/cpu/RayTracer.cpp): a heuristic for the variance, never a bias. Here almost all
// the light is a small sunlit patch on a large floor triangle, seen through a hole in the ceiling; the MIS
// estimate agrees with plain cosine-weighted hemisphere sampling (no area strategy) at 16 times the samples.
TEST(RayTracer, SubTriangleAreaSamplingIsUnbiased) {
    test::GltfWriter w;
    test::TestMaterial grey;
    grey.baseColor = glm::vec4(0.6f, 0.6f, 0.6f, 1.0f);
    const int m = w.addMaterial(grey);
    w.addQuad({-2, 0, 2}, {2, 0, 2}, {2, 0, -2}, {-2, 0, -2}, m);  // floor, facing up
    // Ceiling at y = 2, facing down, with a 0.6 m hole at the centre; its top is sunlit.
    const float a = 0.3f;
    const auto ceiling = [&](float x0, float z0, float x1, float z1) {
        w.addQuad({x0, 2, z0}, {x1, 2, z0}, {x1, 2, z1}, {x0, 2, z1}, m);                  // facing down
        w.addQuad({x0, 2.01f, z1}, {x1, 2.01f, z1}, {x1, 2.01f, z0}, {x0, 2.01f, z0}, m);  // facing up
    };
    ceiling(-2, -2, -a, 2);
    ceiling(a, -2, 2, 2);
    ceiling(-a, -2, a, -a);
    ceiling(-a, a, a, 2);
    w.addSun(glm::normalize(glm::vec3(0.15f, -1.0f, 0.1f)), 5.0f);
    w.addCamera("up", {0.8f, 0.5f, 0.6f}, {0.8f, 2.0f, 0.7f}, 0.8f);  // the ceiling beside the hole
    const scene::Scene s = scene::loadScene(w.write(test::testOutputDir("raytracer"), "patch"));
    const cpu::RayTracer rt(s);
    constexpr int N = 4;
    const auto cam = cpu::ReferenceCamera::from(*s.findCamera("up"), N, N);
    const cpu::ImageF mis = cpu::renderIndirectDiffuse(rt, cam, N, N, {4096, 3});
    // Cosine-weighted hemisphere sampling only, from the same surface points.
    double hemisphere = 0.0;
    std::uint32_t state = 12345u;
    const auto next = [&] {
        state = state * 1664525u + 1013904223u;
        return static_cast<float>(state >> 8) / 16777216.0f;
    };
    constexpr int kSamples = 65536;
    for (int y = 0; y < N; ++y)
        for (int x = 0; x < N; ++x) {
            const glm::vec3 d = cam.rayThroughPixelCentre(x, y, N, N);
            cpu::Hit h;
            ASSERT_TRUE(rt.closestHit(cam.position, d, 1e30f, h));
            const auto sf = rt.surface(h, d);
            const glm::vec3 n = sf.normal, t = glm::normalize(glm::cross(n, glm::vec3(1, 0, 0))),
                            b = glm::cross(n, t);
            glm::dvec3 sum(0.0);
            for (int i = 0; i < kSamples; ++i) {
                const float u1 = next(), u2 = next(), r = std::sqrt(u1), phi = 6.2831853f * u2;
                const glm::vec3 dir =
                    glm::normalize(r * std::cos(phi) * t + r * std::sin(phi) * b + std::sqrt(1.0f - u1) * n);
                cpu::Hit h2;
                if (rt.closestHit(sf.position + n * 1e-4f, dir, 1e30f, h2))
                    sum += glm::dvec3(rt.directDiffuse(rt.surface(h2, dir)));
            }
            hemisphere += (sf.albedo.x * sum.x / kSamples) / (N * N);
        }
    const double estimate = cpu::meanValue(mis, 0);
    std::printf("MIS %.5f, hemisphere only %.5f\n", estimate, hemisphere);
    EXPECT_GT(hemisphere, 0.01);
    EXPECT_NEAR(estimate / hemisphere, 1.0, 0.03) << "MIS " << estimate << ", hemisphere only " << hemisphere;
}

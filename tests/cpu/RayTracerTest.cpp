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

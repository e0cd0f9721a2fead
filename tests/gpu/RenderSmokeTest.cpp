// Whole-frame checks: Sponza renders lit and finite; goldens for the cornell room and Sponza.
#include <gtest/gtest.h>

#include <cmath>

#include "support/GpuTest.h"

using namespace svogi;

namespace {
const std::filesystem::path kAssets = std::filesystem::path(SVOGI_SOURCE_DIR) / "assets";

}  // namespace

class RenderSmoke : public test::GpuTest {};

TEST_F(RenderSmoke, SponzaIsLitAndFinite) {
    frame::Renderer r(test::glContext().info(), test::sponza());
    const auto out = test::renderView(r, scene::defaultCamera(test::sponza().bounds), 256, 144, "final");
    size_t nonFinite = 0, lit = 0;
    double sum = 0.0;
    const size_t pixels = static_cast<size_t>(out.hdr.width) * out.hdr.height;
    for (size_t i = 0; i < pixels; ++i) {
        const float* p = &out.hdr.rgba[i * 4];
        if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) ++nonFinite;
        const float lum = 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2];
        sum += lum;
        if (lum > 0.05f) ++lit;
    }
    std::printf("sponza: mean luminance %.3f, %.1f%% of pixels lit\n", sum / pixels, 100.0 * lit / pixels);
    EXPECT_EQ(nonFinite, 0u);
    EXPECT_GT(static_cast<double>(lit) / pixels, 0.05);
    test::expectMatchesGolden(out.ldr, "sponza-final-256x144", 0.02, 0.02);
}

TEST_F(RenderSmoke, CornellSunGolden) {
    const scene::Scene s = scene::loadScene(kAssets / "scenes/cornell-sun.gltf");
    frame::Renderer r(test::glContext().info(), s);
    const auto out = test::renderView(r, *s.findCamera("front"), 128, 128, "final");
    test::expectMatchesGolden(out.ldr, "cornell-sun-final-128", 0.01, 0.01);
}

TEST_F(RenderSmoke, DataViewsShowTheGBuffer) {
    const scene::Scene s = scene::loadScene(kAssets / "scenes/cornell-sun.gltf");
    frame::Renderer r(test::glContext().info(), s);
    const scene::Camera& cam = *s.findCamera("front");
    const auto albedo = test::renderView(r, cam, 64, 64, "albedo");
    // Left wall red, right wall green (the Cornell reflectances), straight from the material factors.
    const float* left = albedo.hdr.at(2, 32);
    const float* right = albedo.hdr.at(61, 32);
    EXPECT_NEAR(left[0], 0.63f, 0.01f);
    EXPECT_NEAR(left[1], 0.065f, 0.01f);
    EXPECT_NEAR(right[1], 0.45f, 0.01f);
    const auto normal = test::renderView(r, cam, 64, 64, "normal");
    EXPECT_NEAR(normal.hdr.at(2, 32)[0], 1.0f, 1e-3f);    // the left wall faces +X
    EXPECT_NEAR(normal.hdr.at(61, 32)[0], -1.0f, 1e-3f);  // the right wall faces -X
    const auto depth = test::renderView(r, cam, 64, 64, "depth");
    // Through the centre the camera at z = 3.9 sees the back wall (z = -1) or a block in front of it.
    EXPECT_GT(depth.hdr.at(32, 32)[0], 2.0f);
    EXPECT_LT(depth.hdr.at(32, 32)[0], 5.0f);
}

#pragma once
// One headless GL context per test binary; every GPU test fails when GL reports an error during it.
#include <gtest/gtest.h>

#include <string>

#include "cpu/Image.h"
#include "platform/HeadlessContext.h"
#include "frame/Renderer.h"
#include "frame/View.h"
#include "scene/Scene.h"

namespace svogi::test {

platform::HeadlessContext& glContext();

// assets/sponza, loaded once per test binary.
const scene::Scene& sponza();

class GpuTest : public ::testing::Test {
  protected:
    void SetUp() override { glContext().debug().resetErrors(); }
    void TearDown() override {
        EXPECT_EQ(glContext().debug().errorCount(), 0u) << "GL error: " << glContext().debug().lastError();
    }
};

struct Rendered {
    cpu::ImageF hdr;  // linear values of the view
    cpu::Image8 ldr;  // what a PNG would hold
};

// Renders `view` of a scene through a named glTF camera (or the renderer's default).
Rendered renderView(frame::Renderer& renderer, const scene::Camera& camera, int width, int height,
                    const std::string& view, int frames = 1);

// Compares with tests/goldens/<name>.png; writes expected/actual/diff under the test output on failure;
// SVOGI_UPDATE_GOLDENS=1 rewrites the golden instead.
void expectMatchesGolden(const cpu::Image8& actual, const std::string& name, double maxMeanAbs,
                         double maxFractionOver, int threshold = 24);

}  // namespace svogi::test

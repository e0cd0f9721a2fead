// A scene posed from its glTF animation (scene::LoadOptions::time, `--time`) renders as the static file of
// the same pose: assets/scenes/cornell-moving.gltf (a box on a path, a turning sun) at 0.6 s and 1.5 s
// against cornell-moving-at-0.6.gltf and -at-1.5.gltf, GPU views and the CPU reference.
#include <gtest/gtest.h>

#include "cpu/RayTracer.h"
#include "support/GpuTest.h"

using namespace svogi;

namespace {
const std::filesystem::path kScenes = std::filesystem::path(SVOGI_SOURCE_DIR) / "assets/scenes";
constexpr int kPixels = 128;

cpu::ImageF gpuView(const scene::Scene& s, const char* view) {
    frame::Renderer r(test::glContext().info(), s);
    r.octree().settings.levels = 7;
    return test::renderView(r, *s.findCamera("front"), kPixels, kPixels, view).hdr;
}
}  // namespace

class Animation : public test::GpuTest {};

TEST_F(Animation, CornellMovingPosedAtATimeRendersAsItsStaticTwin) {
    for (const char* t : {"0.6", "1.5"}) {
        SCOPED_TRACE(t);
        const scene::Scene posed = scene::loadScene(kScenes / "cornell-moving.gltf", {std::stod(t)});
        const scene::Scene twin =
            scene::loadScene(kScenes / (std::string("cornell-moving-at-") + t + ".gltf"));
        EXPECT_EQ(posed.animationCount, 1u);
        EXPECT_DOUBLE_EQ(posed.animationDuration, 2.0);
        for (const char* view : {"direct-diffuse", "indirect-diffuse"}) {
            const double mae = cpu::relativeMeanAbsoluteError(gpuView(posed, view), gpuView(twin, view));
            std::printf("cornell-moving at %s s, %s: relative MAE %.4f against the static file\n", t, view,
                        mae);
            EXPECT_LE(mae, 0.01) << view;
        }
        const cpu::RayTracer a(posed), b(twin);
        const auto cam = cpu::ReferenceCamera::from(*posed.findCamera("front"), kPixels, kPixels);
        EXPECT_LE(cpu::relativeMeanAbsoluteError(cpu::renderDirectDiffuse(a, cam, kPixels, kPixels),
                                                 cpu::renderDirectDiffuse(b, cam, kPixels, kPixels)),
                  1e-3)
            << "CPU reference";
    }
    // Not posed, the file shows its nodes' own transforms: not the pose at 0.6 s.
    const scene::Scene still = scene::loadScene(kScenes / "cornell-moving.gltf");
    const scene::Scene twin = scene::loadScene(kScenes / "cornell-moving-at-0.6.gltf");
    EXPECT_GT(
        cpu::relativeMeanAbsoluteError(gpuView(still, "indirect-diffuse"), gpuView(twin, "indirect-diffuse")),
        0.05);
}

// The trace spread over frames (GiSettings::spreadFrames, what `svogi view` uses on llvmpipe): a still camera
// traces a quarter of the pixels a frame and converges to the full trace exactly; after the camera moves, the
// light reprojected from the last frame is close to the full trace at once, and exact a few frames later.
#include <gtest/gtest.h>

#include <cstring>

#include "gl/Readback.h"
#include "support/GpuTest.h"

using namespace svogi;

namespace {
const std::filesystem::path kScenes = std::filesystem::path(SVOGI_SOURCE_DIR) / "assets/scenes";
constexpr int kPixels = 96;

frame::FrameInput frameAt(const frame::CameraView& camera) {
    frame::FrameInput in;
    in.camera = camera;
    in.width = kPixels;
    in.height = kPixels;
    in.view = *frame::parseView("indirect-diffuse");
    return in;
}

cpu::ImageF rendered(frame::Renderer& r, const frame::CameraView& camera) {
    r.render(frameAt(camera));
    return gl::readRgbaFloat(r.hdr());
}

bool identical(const cpu::ImageF& a, const cpu::ImageF& b) {
    return a.width == b.width && a.height == b.height && a.rgba.size() == b.rgba.size() &&
           std::memcmp(a.rgba.data(), b.rgba.data(), a.rgba.size() * sizeof(float)) == 0;
}
}  // namespace

class SpreadTrace : public test::GpuTest {};

TEST_F(SpreadTrace, AStillCameraConvergesToTheFullTraceAndAMovedOneIsReprojected) {
    const scene::Scene s = scene::loadScene(kScenes / "cornell-sun.gltf");
    const scene::Camera& cam = *s.findCamera("front");
    const glm::vec3 target = cam.position + 3.0f * cam.forward();
    const frame::CameraView before = frame::lookAtView(cam.position, target, cam.yfov, kPixels, kPixels);
    // A step sideways and up, still looking at the same point: most of the view stays, shifted.
    const frame::CameraView after =
        frame::lookAtView(cam.position + glm::vec3(0.25f, 0.1f, 0.0f), target, cam.yfov, kPixels, kPixels);
    for (const bool half : {false, true}) {
        SCOPED_TRACE(half ? "half resolution" : "full resolution");
        frame::Renderer full(test::glContext().info(), s);
        full.octree().settings.levels = 6;
        full.gi().settings.sampling = half ? gi::TraceSampling::Half : gi::TraceSampling::Full;
        const cpu::ImageF reference = rendered(full, after);
        // Disoccluded pixels traced at once (--spread-fill off), or filled from their traced neighbours (on).
        for (const bool fill : {false, true}) {
            SCOPED_TRACE(fill ? "holes filled" : "holes traced");
            const char* what =
                half ? (fill ? "half, filled" : "half, traced") : (fill ? "full, filled" : "full, traced");
            frame::Renderer spread(test::glContext().info(), s);
            spread.octree().settings.levels = 6;
            spread.gi().settings.sampling = half ? gi::TraceSampling::Half : gi::TraceSampling::Full;
            spread.gi().settings.spreadFrames = 4;
            spread.gi().settings.spreadFillHoles = fill;
            // The first frame has no history: every pixel is traced.
            rendered(spread, before);
            EXPECT_DOUBLE_EQ(spread.gi().lastTracedFraction(), 1.0);
            rendered(spread, before);
            const double still = spread.gi().lastTracedFraction();
            std::printf("%s: still camera, %.3f of the pixels traced\n", what, still);
            EXPECT_NEAR(still, 0.25, 0.01);

            // Moved: the quarter due is traced, the rest reprojected; the disocclusions traced or filled.
            const cpu::ImageF moved = rendered(spread, after);
            const double traced = spread.gi().lastTracedFraction();
            const double mae = cpu::relativeMeanAbsoluteError(moved, reference);
            std::printf(
                "%s: first frame after the move, %.3f traced, relative MAE %.4f against the full trace\n",
                what, traced, mae);
            if (fill) {
                EXPECT_NEAR(traced, 0.25, 0.01);  // a moving camera costs what a still one does
            } else {
                EXPECT_LT(traced, 0.5);
                EXPECT_GT(traced, 0.26);  // some disocclusion at the image's edges
            }
            EXPECT_GT(mae, 0.0);  // reprojected light is not traced light
            EXPECT_LT(mae, (half ? 0.07 : 0.04) * (fill ? 1.4 : 1.0));
            // Three more still frames: every phase has been traced from this camera.
            for (int f = 0; f < 2; ++f) rendered(spread, after);
            const cpu::ImageF converged = rendered(spread, after);
            EXPECT_TRUE(identical(converged, reference))
                << "relative MAE " << cpu::relativeMeanAbsoluteError(converged, reference);
        }
    }
}

TEST_F(SpreadTrace, OtherConeSettingsAreTracedWholeAtOnce) {
    const scene::Scene s = scene::loadScene(kScenes / "cornell-sun.gltf");
    const frame::CameraView camera = frame::makeCameraView(*s.findCamera("front"), kPixels, kPixels);
    frame::Renderer spread(test::glContext().info(), s);
    spread.octree().settings.levels = 6;
    spread.gi().settings.spreadFrames = 2;
    rendered(spread, camera);
    rendered(spread, camera);
    EXPECT_NEAR(spread.gi().lastTracedFraction(), 0.5, 0.01);
    spread.gi().settings.coneCount = 3;  // a history of other light: not reused
    const cpu::ImageF changed = rendered(spread, camera);
    EXPECT_DOUBLE_EQ(spread.gi().lastTracedFraction(), 1.0);

    frame::Renderer full(test::glContext().info(), s);
    full.octree().settings.levels = 6;
    full.gi().settings.sampling = gi::TraceSampling::Full;  // a spread trace traces its whole grid in turn
    full.gi().settings.coneCount = 3;
    EXPECT_TRUE(identical(changed, rendered(full, camera)));
    rendered(spread, camera);
    EXPECT_NEAR(spread.gi().lastTracedFraction(), 0.5, 0.01);
    spread.octree().settings.levels = 5;  // another octree: its light is other light
    rendered(spread, camera);
    EXPECT_DOUBLE_EQ(spread.gi().lastTracedFraction(), 1.0);
}

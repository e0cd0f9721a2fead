// The adaptive trace (GiSettings::sampling = adaptive, gi/refine.comp): a coarse grid traced, each finer grid
// interpolated where its coarse neighbours agree and traced where they do not. It must stay close to the
// full trace, trace every silhouette as the full trace does, trace fewer pixels, and, with no tolerance,
// be the full trace at every level count.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "support/GpuTest.h"

using namespace svogi;

namespace {
const std::filesystem::path kScenes = std::filesystem::path(SVOGI_SOURCE_DIR) / "assets/scenes";
constexpr int kPixels = 128;

struct Traced {
    cpu::ImageF hdr;
    double tracedShare = 0;  // traced surface pixels (every level) over the image's surface pixels
};

Traced trace(frame::Renderer& r, const scene::Camera& cam, const char* view = "indirect-diffuse") {
    r.gi().setCounting(true);
    Traced t{test::renderView(r, cam, kPixels, kPixels, view).hdr, 0.0};
    const gi::TraceCosts& c = r.gi().lastCosts();
    t.tracedShare =
        c.surfacePixels > 0 ? static_cast<double>(c.pixels) / static_cast<double>(c.surfacePixels) : 0.0;
    r.gi().setCounting(false);
    return t;
}

// Relative MAE over the pixels beside a silhouette (a 4-neighbour more than 10 % nearer or farther).
double silhouetteError(const cpu::ImageF& a, const cpu::ImageF& reference, const cpu::ImageF& depth) {
    double error = 0.0, sum = 0.0;
    for (int y = 1; y + 1 < kPixels; ++y)
        for (int x = 1; x + 1 < kPixels; ++x) {
            const float d = depth.at(x, y)[0];
            bool edge = false;
            for (const auto& [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}})
                edge = edge || std::abs(depth.at(x + dx, y + dy)[0] - d) > 0.1f * d;
            if (!edge) continue;
            for (int c = 0; c < 3; ++c) {
                error += std::abs(a.at(x, y)[c] - reference.at(x, y)[c]);
                sum += reference.at(x, y)[c];
            }
        }
    return sum > 0.0 ? error / sum : 0.0;
}
}  // namespace

class AdaptiveTrace : public test::GpuTest {};

TEST_F(AdaptiveTrace, StaysCloseToTheFullTraceTracesItsSilhouettesAndTracesLess) {
    for (const char* file : {"cornell-sun.gltf", "cornell-emissive.gltf"}) {
        SCOPED_TRACE(file);
        const scene::Scene s = scene::loadScene(kScenes / file);
        const scene::Camera& cam = *s.findCamera("front");
        frame::Renderer whole(test::glContext().info(), s);
        whole.octree().settings.levels = 7;
        whole.gi().settings.sampling = gi::TraceSampling::Full;
        const Traced full = trace(whole, cam);
        EXPECT_DOUBLE_EQ(full.tracedShare, 1.0);
        const cpu::ImageF depth = test::renderView(whole, cam, kPixels, kPixels, "depth").hdr;
        for (const gi::TraceSampling sampling : {gi::TraceSampling::Adaptive, gi::TraceSampling::Half}) {
            const bool adaptive = sampling == gi::TraceSampling::Adaptive;
            // A renderer of its own: no pixel the trace misses can keep another trace's light.
            frame::Renderer r(test::glContext().info(), s);
            r.octree().settings.levels = 7;
            r.gi().settings.sampling = sampling;
            const Traced t = trace(r, cam);
            const double mae = cpu::relativeMeanAbsoluteError(t.hdr, full.hdr);
            const double edges = silhouetteError(t.hdr, full.hdr, depth);
            std::printf(
                "%s, %s trace: %.3f of the surface pixels traced, relative MAE %.4f against the full "
                "trace, on silhouettes %.4f\n",
                file, adaptive ? "adaptive" : "half-resolution", t.tracedShare, mae, edges);
            if (!adaptive) {
                // The upsample's silhouettes, for scale: it interpolates across what the adaptive trace
                // traces.
                EXPECT_GT(edges, 0.01);
                continue;
            }
            EXPECT_GT(mae, 0.0) << "the adaptive path was not taken";
            EXPECT_LE(mae, 0.02);
            // Across a silhouette nothing is interpolated; along one it is (its pixels on a coarse row).
            EXPECT_LE(edges, 0.01);
            EXPECT_LT(t.tracedShare, 0.7);
            EXPECT_GT(t.tracedShare, 1.0 / 16.0);  // the coarse grid, at least
        }
    }
}

TEST_F(AdaptiveTrace, APixelWhoseNeighboursLieOnAnotherSurfaceIsTracedWhateverTheirLight) {
    // The largest tolerance lets almost any light agree: what still lists a pixel is the surface test. A
    // pixel between two or four traced pixels of the coarse grid, one of them more than 10 % nearer or
    // farther, must be traced, and then holds the full trace's light to the bit.
    const scene::Scene s = scene::loadScene(kScenes / "cornell-sun.gltf");
    const scene::Camera& cam = *s.findCamera("front");
    frame::Renderer whole(test::glContext().info(), s);
    whole.octree().settings.levels = 6;
    whole.gi().settings.sampling = gi::TraceSampling::Full;
    const cpu::ImageF full = test::renderView(whole, cam, kPixels, kPixels, "indirect-diffuse").hdr;
    const cpu::ImageF depth = test::renderView(whole, cam, kPixels, kPixels, "depth").hdr;
    frame::Renderer r(test::glContext().info(), s);
    r.octree().settings.levels = 6;
    r.gi().settings.sampling = gi::TraceSampling::Adaptive;
    r.gi().settings.adaptiveLevels = 1;
    r.gi().settings.adaptiveTolerance = 1.0f;
    const Traced t = trace(r, cam);
    // The grids are in GL's pixels (y up), the readback's rows top down: the coarse grid is where x and
    // GL's y are even.
    const auto at = [](const cpu::ImageF& img, int x, int glY) { return img.at(x, kPixels - 1 - glY); };
    int across = 0, differ = 0;
    for (int y = 0; y + 1 < kPixels; ++y)
        for (int x = 0; x + 1 < kPixels; ++x) {
            if ((x & 1) == 0 && (y & 1) == 0) continue;
            const float d = at(depth, x, y)[0];
            bool other = false;
            for (int i = 0; i < 4; ++i) {
                const int ox = i & 1, oy = i >> 1;
                if ((ox && !(x & 1)) || (oy && !(y & 1))) continue;  // on a coarse column or row
                other = other || std::abs(at(depth, (x & ~1) + 2 * ox, (y & ~1) + 2 * oy)[0] - d) > 0.1f * d;
            }
            if (!other || d <= 0.0f) continue;
            ++across;
            if (std::memcmp(at(t.hdr, x, y), at(full, x, y), 3 * sizeof(float)) != 0) ++differ;
        }
    std::printf("tolerance 1: %.3f traced; %d pixels beside another surface, %d not the full trace's\n",
                t.tracedShare, across, differ);
    EXPECT_GT(across, 50);
    EXPECT_EQ(differ, 0);
}

TEST_F(AdaptiveTrace, WithNoToleranceEveryLevelCountIsTheFullTrace) {
    // Neighbours agree only where their light is the same to the bit: every other pixel is traced at its own
    // level, through every grid, so the image is the full trace's but for the coarse grids' half-float store.
    const scene::Scene s = scene::loadScene(kScenes / "cornell-sun.gltf");
    const scene::Camera& cam = *s.findCamera("front");
    frame::Renderer whole(test::glContext().info(), s);
    whole.octree().settings.levels = 6;
    whole.gi().settings.sampling = gi::TraceSampling::Full;
    for (const char* view : {"indirect-diffuse", "indirect-specular", "ao"}) {
        SCOPED_TRACE(view);
        const cpu::ImageF full = test::renderView(whole, cam, kPixels, kPixels, view).hdr;
        for (int levels = 1; levels <= static_cast<int>(gpu::kMaxAdaptiveLevels); ++levels) {
            SCOPED_TRACE(levels);
            // A renderer of its own for each: no pixel a grid misses can keep an earlier trace's light.
            frame::Renderer r(test::glContext().info(), s);
            r.octree().settings.levels = 6;
            r.gi().settings.sampling = gi::TraceSampling::Adaptive;
            r.gi().settings.adaptiveTolerance = 0.0f;
            r.gi().settings.adaptiveLevels = levels;
            const Traced t = trace(r, cam, view);
            const double mae = cpu::relativeMeanAbsoluteError(t.hdr, full);
            std::printf(
                "%s, %d levels, no tolerance: %.3f traced, relative MAE %.5f against the full trace\n", view,
                levels, t.tracedShare, mae);
            EXPECT_LE(mae, 0.002);
            EXPECT_GT(t.tracedShare, 0.5);
        }
    }
}

TEST_F(AdaptiveTrace, AStaticSceneGivesTheSameFrameEveryTime) {
    // The refine's work groups append their ranges of the trace's list in whatever order they run; each
    // pixel's light must not depend on it.
    const scene::Scene s = scene::loadScene(kScenes / "cornell-emissive.gltf");
    const scene::Camera& cam = *s.findCamera("front");
    frame::Renderer r(test::glContext().info(), s);
    r.octree().settings.levels = 6;
    r.gi().settings.sampling = gi::TraceSampling::Adaptive;
    const cpu::ImageF a = test::renderView(r, cam, kPixels, kPixels, "final").hdr;
    const cpu::ImageF b = test::renderView(r, cam, kPixels, kPixels, "final").hdr;
    ASSERT_EQ(a.rgba.size(), b.rgba.size());
    EXPECT_EQ(std::memcmp(a.rgba.data(), b.rgba.data(), a.rgba.size() * sizeof(float)), 0);
}

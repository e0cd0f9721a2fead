// Cone-traced indirect diffuse against the CPU Monte-Carlo reference (assets/scenes/README.md views), the
// red wall's colour bleeding, light leaking into a sealed room, and frame-to-frame stability.
//
// The targets (#10): a relative mean absolute error of at most 0.25 in both Cornell rooms and a sealed-room
// leak of at most 1.5 %, at the default cones (12 x 45 degrees; docs/quality.md has the figures). Measured
// 2026-12-25 with the quadrant walls: cornell-sun 0.234, cornell-emissive 0.2158, sealed room 1.20 % (with
// one wall per cone 0.231, 0.2486 and 1.28 %; before the faces' mean irradiance and the wall fill 0.222,
// 0.2502, just over its target, and 1.30 %; with the 6 x 60 degree cones before that: 0.284, 0.283 and
// 1.84 %). cornell-emissive needs both the
// wide footprint and the near-field probe to come near its target (6 x 60 degree cones, 2026-12-15: 0.296;
// 0.328 without the probe, 0.398 with the narrow footprint).
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "cpu/RayTracer.h"
#include "gl/Readback.h"
#include "support/GltfWriter.h"
#include "support/GpuTest.h"

using namespace svogi;

namespace {

const std::filesystem::path kScenes = std::filesystem::path(SVOGI_SOURCE_DIR) / "assets/scenes";
constexpr int kPixels = 128;
constexpr int kReferenceSamples = 1024;
constexpr double kMaeTarget = 0.25;
constexpr double kLeakBound = 0.015;
constexpr double kEnergyBound = 0.30;  // |mean(gpu) / mean(reference) - 1|; cornell-sun carries 0.81

void saveSideBySide(const std::string& name, const cpu::ImageF& gpu, const cpu::ImageF& ref) {
    const auto dir = test::testOutputDir("indirect");
    cpu::writeHdr(dir / (name + "-gpu.hdr"), gpu);
    cpu::writeHdr(dir / (name + "-reference.hdr"), ref);
}

struct Comparison {
    double mae;
    cpu::ImageF gpu, ref;
};

// The CPU reference for a scene's camera, computed once per test run (several tests compare against it).
const cpu::ImageF& referenceIndirect(const std::string& file, const std::string& camera) {
    static std::map<std::string, cpu::ImageF> cache;
    const std::string key = file + "/" + camera;
    if (auto it = cache.find(key); it != cache.end()) return it->second;
    const scene::Scene s = scene::loadScene(kScenes / file);
    cpu::RayTracer rt(s);
    const scene::Camera& cam = *s.findCamera(camera);
    return cache[key] = cpu::renderIndirectDiffuse(rt, cpu::ReferenceCamera::from(cam, kPixels, kPixels),
                                                   kPixels, kPixels, {kReferenceSamples, 1});
}

// rays: the diffuse cones' rays (GiSettings::coneRays; 0 marches them, -1 keeps the default).
Comparison compareIndirect(const std::string& file, const std::string& camera, int cones = 0,
                           float apertureDeg = 0.0f, int levels = 7 /* 128^3 */, int rays = -1) {
    const scene::Scene s = scene::loadScene(kScenes / file);
    frame::Renderer r(test::glContext().info(), s);
    r.octree().settings.levels = levels;
    if (cones > 0) r.gi().settings.coneCount = cones;
    if (apertureDeg > 0.0f) r.gi().settings.apertureDeg = apertureDeg;
    if (rays >= 0) r.gi().settings.coneRays = rays;
    auto out = test::renderView(r, *s.findCamera(camera), kPixels, kPixels, "indirect-diffuse");
    const cpu::ImageF& ref = referenceIndirect(file, camera);
    return {cpu::relativeMeanAbsoluteError(out.hdr, ref), std::move(out.hdr), ref};
}

}  // namespace

class IndirectAccuracy : public test::GpuTest {};

TEST_F(IndirectAccuracy, CornellSunAgainstReference) {
    const auto c = compareIndirect("cornell-sun.gltf", "front");
    saveSideBySide("cornell-sun", c.gpu, c.ref);
    std::printf(
        "cornell-sun indirect-diffuse at 128^3: relative MAE %.3f (gpu mean %.4f, reference mean %.4f)\n",
        c.mae, cpu::meanValue(c.gpu, 1), cpu::meanValue(c.ref, 1));
    EXPECT_LE(c.mae, kMaeTarget);
    EXPECT_NEAR(cpu::meanValue(c.gpu, 1) / cpu::meanValue(c.ref, 1), 1.0, kEnergyBound) << "indirect energy";
}

TEST_F(IndirectAccuracy, CornellEmissiveAgainstReference) {
    const auto c = compareIndirect("cornell-emissive.gltf", "front");
    saveSideBySide("cornell-emissive", c.gpu, c.ref);
    std::printf(
        "cornell-emissive indirect-diffuse at 128^3: relative MAE %.4f (gpu mean %.4f, reference mean "
        "%.4f)\n",
        c.mae, cpu::meanValue(c.gpu, 1), cpu::meanValue(c.ref, 1));
    EXPECT_LE(c.mae, kMaeTarget);
    EXPECT_NEAR(cpu::meanValue(c.gpu, 1) / cpu::meanValue(c.ref, 1), 1.0, kEnergyBound) << "indirect energy";
}

// The nearest level alone (--level-blend off, the faster setting that `view` takes on llvmpipe): further from
// the reference than the blend (12 x 45 degree cones: cornell-sun 0.247 against 0.231, cornell-emissive 0.255
// against 0.249, 2026-12-24, later; 0.245 against 0.222 and 0.258 against 0.250 before the wall fill; 6 x 60:
// 0.300 against 0.268, 0.340 against 0.296), within a bound that a broken level choice (a level off by one)
// would leave.
TEST_F(IndirectAccuracy, TheNearestLevelAloneStaysNearTheReference) {
    for (const char* file : {"cornell-sun.gltf", "cornell-emissive.gltf"}) {
        const scene::Scene s = scene::loadScene(kScenes / file);
        frame::Renderer r(test::glContext().info(), s);
        r.octree().settings.levels = 7;
        r.gi().settings.levelBlend = false;
        const auto out = test::renderView(r, *s.findCamera("front"), kPixels, kPixels, "indirect-diffuse");
        const cpu::ImageF& ref = referenceIndirect(file, "front");
        const double mae = cpu::relativeMeanAbsoluteError(out.hdr, ref);
        const double energy = cpu::meanValue(out.hdr, 1) / cpu::meanValue(ref, 1);
        std::printf("%s with the nearest level alone: relative MAE %.3f, energy %.2f\n", file, mae, energy);
        EXPECT_LE(mae, 0.31) << file;
        EXPECT_NEAR(energy, 1.0, kEnergyBound) << file;
    }
}

// Sixteen 40-degree cones run far more loop iterations per pixel than six wide ones. llvmpipe shares one
// budget of 65535 iterations among all the loops of a shader invocation and then ends them all early, which
// once left this image at half its energy (MAE 0.54, when octree descents were loops).
TEST_F(IndirectAccuracy, SixteenNarrowConesAreTracedToTheEnd) {
    const auto c = compareIndirect("cornell-emissive.gltf", "front", 16, 40.0f);
    std::printf("cornell-emissive with 16 x 40 degree cones: relative MAE %.3f, energy %.2f\n", c.mae,
                cpu::meanValue(c.gpu, 1) / cpu::meanValue(c.ref, 1));
    EXPECT_LE(c.mae, kMaeTarget);
    EXPECT_NEAR(cpu::meanValue(c.gpu, 1) / cpu::meanValue(c.ref, 1), 1.0, 0.15) << "indirect energy";
}

// The diffuse cones marched (--cone-rays 0, the default until 2026-12-25, last): the setting keeps the
// targets it met (cornell-sun 0.231, cornell-emissive 0.2132; cast as 16 rays each: 0.187 and 0.2227).
TEST_F(IndirectAccuracy, TheMarchedConesStayNearTheReference) {
    for (const char* file : {"cornell-sun.gltf", "cornell-emissive.gltf"}) {
        const auto c = compareIndirect(file, "front", 0, 0.0f, 7, 0);
        const double energy = cpu::meanValue(c.gpu, 1) / cpu::meanValue(c.ref, 1);
        std::printf("%s, the cones marched: relative MAE %.4f, energy %.2f\n", file, c.mae, energy);
        EXPECT_LE(c.mae, kMaeTarget) << file;
        EXPECT_NEAR(energy, 1.0, kEnergyBound) << file;
    }
}

// The most rays the setting allows (gpu::kMaxConeRays) on sixteen 40-degree cones: 512 rays a pixel, each
// marched to its first surface, within llvmpipe's loop budget (SixteenNarrowConesAreTracedToTheEnd, above),
// which would leave the later cones' rays dark: a shader copy whose rays all end after 6,000 steps in all, as
// a spent budget ends them, fails it (MAE 0.328, energy 0.75; 0.215 and 0.91 traced to the end).
TEST_F(IndirectAccuracy, TheMostRaysPerConeAreTracedToTheEnd) {
    const auto c = compareIndirect("cornell-emissive.gltf", "front", 16, 40.0f, 7, gpu::kMaxConeRays);
    const double energy = cpu::meanValue(c.gpu, 1) / cpu::meanValue(c.ref, 1);
    std::printf("cornell-emissive, 16 x 40 degree cones of %u rays: relative MAE %.3f, energy %.2f\n",
                gpu::kMaxConeRays, c.mae, energy);
    EXPECT_LE(c.mae, kMaeTarget);
    EXPECT_NEAR(energy, 1.0, 0.15) << "indirect energy";
}

// A 512^3 tree has three levels below its top map, one more than every other test's: the trace compiled for
// that depth must reach its leaves (with the two steps of a 256^3 tree's program it read interior nodes as
// leaves: MAE 0.543). 0.251 with the 12 x 45 degree cones and the wall fill (0.257 before it; 0.301 with 6 x
// 60).
constexpr double kDeepTreeMaeBound = 0.30;
TEST_F(IndirectAccuracy, ADeeperTreeIsTracedThroughItsLevels) {
    const auto c = compareIndirect("cornell-sun.gltf", "front", 0, 0.0f, 9);
    std::printf("cornell-sun indirect-diffuse at 512^3: relative MAE %.3f, energy %.2f\n", c.mae,
                cpu::meanValue(c.gpu, 1) / cpu::meanValue(c.ref, 1));
    EXPECT_LE(c.mae, kDeepTreeMaeBound);
    EXPECT_NEAR(cpu::meanValue(c.gpu, 1) / cpu::meanValue(c.ref, 1), 1.0, kEnergyBound) << "indirect energy";
}

TEST_F(IndirectAccuracy, RedWallTintsTheFloorAndTheTallBlock) {
    const scene::Scene s = scene::loadScene(kScenes / "cornell-sun.gltf");
    frame::Renderer r(test::glContext().info(), s);
    r.octree().settings.levels = 7;
    const scene::Camera& cam = *s.findCamera("front");
    const auto out = test::renderView(r, cam, kPixels, kPixels, "indirect-diffuse");
    cpu::RayTracer rt(s);
    const auto rc = cpu::ReferenceCamera::from(cam, kPixels, kPixels);
    // Red over green in the indirect light, relative to the albedo's own ratio (white is 0.725 / 0.71).
    double floorR = 0, floorG = 0, farR = 0, farG = 0, blockR = 0, blockG = 0;
    for (int y = 0; y < kPixels; ++y)
        for (int x = 0; x < kPixels; ++x) {
            cpu::Hit h;
            const glm::vec3 d = rc.rayThroughPixelCentre(x, y, kPixels, kPixels);
            if (!rt.closestHit(rc.position, d, 1e30f, h)) continue;
            const auto sf = rt.surface(h, d);
            const float* p = out.hdr.at(x, y);
            if (sf.normal.y > 0.9f && sf.position.y < 0.01f && sf.position.x < -0.7f) {
                floorR += p[0];
                floorG += p[1];
            } else if (sf.normal.y > 0.9f && sf.position.y < 0.01f && sf.position.x > 0.2f &&
                       sf.position.x < 0.7f) {
                farR += p[0];
                farG += p[1];
            } else if (sf.normal.x < -0.7f && sf.position.y > 0.1f && sf.position.x > -0.9f &&
                       sf.position.x < 0.9f) {
                blockR += p[0];
                blockG += p[1];
            }
        }
    std::printf(
        "cornell-sun indirect red/green: floor by the red wall %.2f, floor further right %.2f, block face "
        "towards the red wall %.2f\n",
        floorR / floorG, farR / farG, blockR / blockG);
    ASSERT_GT(floorG, 0.0);
    ASSERT_GT(blockG, 0.0);
    EXPECT_GT(floorR / floorG, 1.3) << "the red wall must tint the floor next to it";
    EXPECT_GT(floorR / floorG, 1.1 * (farR / farG)) << "more red near the red wall than away from it";
    EXPECT_GT(blockR / blockG, 1.2) << "the red wall must tint the face of the tall block turned towards it";
}

namespace {
// The sealed room's (or a variant's) light at 128^3: the mean indirect light inside and direct light outside.
struct InsideOutside {
    double inside = 0, outside = 0;
};
InsideOutside sealedRoomLight(const scene::Scene& s, const char* what) {
    frame::Renderer r(test::glContext().info(), s);
    r.octree().settings.levels = 7;
    const auto inside = test::renderView(r, *s.findCamera("inside"), kPixels, kPixels, "indirect-diffuse");
    const auto outside = test::renderView(r, *s.findCamera("outside"), kPixels, kPixels, "direct-diffuse");
    const InsideOutside l{cpu::meanValue(inside.hdr), cpu::meanValue(outside.hdr)};
    std::printf("%s at 128^3: inside mean indirect %.5f, outside mean direct %.4f, leak %.2f%%\n", what,
                l.inside, l.outside, 100.0 * l.inside / l.outside);
    return l;
}
}  // namespace

TEST_F(IndirectAccuracy, SealedRoomDoesNotLeak) {
    const InsideOutside l = sealedRoomLight(scene::loadScene(kScenes / "sealed-room.gltf"), "sealed room");
    EXPECT_GT(l.outside, 0.05);
    EXPECT_LE(l.inside, kLeakBound * l.outside) << "light leaks into the closed room";
}

// A point light outside the sealed room, the sun taken away: its light reaches the voxels inside only when
// the injection's shadow rays (voxelVisibility, which passes empty nodes without looking them up) miss the
// walls. 0.86 % here (128^3); unshadowed (the rays returning 1) 14.4 %, and with the skip carried 8 steps too
// far past each empty node 6.0 %.
TEST_F(IndirectAccuracy, APointLightOutsideTheSealedRoomStaysOutside) {
    scene::Scene s = scene::loadScene(kScenes / "sealed-room.gltf");
    scene::Light lamp;
    lamp.name = "lamp";
    lamp.type = scene::LightType::Point;
    lamp.intensity = 30.0f;
    lamp.position = {0.4f, 1.2f, 2.2f};
    s.lights = {lamp};
    const InsideOutside l = sealedRoomLight(s, "sealed room, a point light outside");
    EXPECT_GT(l.outside, 0.01);
    EXPECT_LE(l.inside, kLeakBound * l.outside) << "the point light's shadow rays pass through the walls";
}

TEST_F(IndirectAccuracy, HalfResolutionTraceMatchesFullResolution) {
    // Traced at half width and height and upsampled by depth and normal, the indirect light stays close to
    // the full-resolution trace; the emissive scene's sharp panel edges cost it most.
    for (const auto& [file, bound] : {std::pair{"cornell-sun.gltf", 0.06}, {"cornell-emissive.gltf", 0.15}}) {
        const scene::Scene s = scene::loadScene(kScenes / file);
        frame::Renderer r(test::glContext().info(), s);
        r.octree().settings.levels = 7;
        const scene::Camera& cam = *s.findCamera("front");
        r.gi().settings.sampling = gi::TraceSampling::Full;
        const auto full = test::renderView(r, cam, kPixels, kPixels, "indirect-diffuse");
        r.gi().settings.sampling = gi::TraceSampling::Half;
        const auto half = test::renderView(r, cam, kPixels, kPixels, "indirect-diffuse");
        const double mae = cpu::relativeMeanAbsoluteError(half.hdr, full.hdr);
        // Along silhouettes (a 4-neighbour more than 10 % nearer or farther) the upsample must keep each
        // side's own light rather than blend across the edge.
        const auto depth = test::renderView(r, cam, kPixels, kPixels, "depth");
        double edgeError = 0.0, edgeSum = 0.0;
        for (int y = 1; y + 1 < kPixels; ++y)
            for (int x = 1; x + 1 < kPixels; ++x) {
                const float d = depth.hdr.at(x, y)[0];
                bool edge = false;
                for (const auto& [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}})
                    edge = edge || std::abs(depth.hdr.at(x + dx, y + dy)[0] - d) > 0.1f * d;
                if (!edge) continue;
                for (int c = 0; c < 3; ++c) {
                    edgeError += std::abs(half.hdr.at(x, y)[c] - full.hdr.at(x, y)[c]);
                    edgeSum += full.hdr.at(x, y)[c];
                }
            }
        std::printf(
            "%s: half-resolution trace against full resolution, relative MAE %.3f, on silhouettes %.3f\n",
            file, mae, edgeError / edgeSum);
        EXPECT_GT(mae, 0.0) << "the half-resolution path was not taken";
        EXPECT_LE(mae, bound) << file;
        // 0.14 (sun) and 0.38 (emissive) with plain bilinear weights.
        EXPECT_LE(edgeError / edgeSum, 0.10) << file << " on silhouettes";
    }
}

TEST_F(IndirectAccuracy, StaticSceneRebuiltEveryFrameIsStable) {
    const scene::Scene s = scene::loadScene(kScenes / "cornell-sun.gltf");
    frame::Renderer r(test::glContext().info(), s);
    r.octree().settings.levels = 6;
    ASSERT_TRUE(r.octree().settings.rebuildEveryFrame);
    const scene::Camera& cam = *s.findCamera("front");
    const auto a = test::renderView(r, cam, 96, 96, "final");
    const auto b = test::renderView(r, cam, 96, 96, "final");
    const auto c = test::renderView(r, cam, 96, 96, "final");
    EXPECT_EQ(a.ldr.rgba, b.ldr.rgba);
    EXPECT_EQ(b.ldr.rgba, c.ldr.rgba);
    EXPECT_EQ(a.hdr.rgba, c.hdr.rgba);
}

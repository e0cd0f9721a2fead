// The generated room suite (tests/support/RoomSuite.h) against its cached CPU references: indirect-diffuse
// relative MAE and energy per room at 128^3, 128x128, default cones, the ideal CPU cone tracer's figure
// beside each, direct-diffuse against the exact CPU value, and the leak of the sealed variants.
//
// CI runs a handful of rooms from each half (RoomSuite.HandfulOfRooms); the whole sweep, which writes the
// tables and images of docs/quality.md, is disabled by default:
//   build/tests/svogi_gpu_tests --gtest_also_run_disabled_tests --gtest_filter='RoomSuiteSweep.*'
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>

#include "cpu/RayTracer.h"
#include "support/GltfWriter.h"
#include "support/GpuTest.h"
#include "support/RoomSuite.h"

using namespace svogi;

namespace {

constexpr int kPixels = 128;
constexpr int kLevels = 7;  // 128^3

struct HandfulBound {
    std::uint32_t seed;
    double mae;
};
// Rooms of both halves and every lighting kind: their relative MAE with the default 12 x 45 degree cones
// (docs/quality.md, "Twelve cones") plus 0.05, or less where a bound is to catch one change; after the
// arrows, with the faces' mean irradiance and the wall fill (the default since 2026-12-24, later), then with
// the quadrant walls (since 2026-12-25). In brackets: the figure with 6 x 60 degree cones and the clip by the
// share in front, then with the all-or-nothing clip, before the near field's tilted and side probes, and when
// the suite was made (2026-12-15). Room 10's wall beside a low strip light is what those probes are for: it
// failed without either with six cones (0.509; 0.411 with the tilted probe alone). Room 16 failed with six
// cones and the probe's leaves opaque from every side (0.451), which its bound no longer separates from
// today's 0.411 (0.445 before the wall fill); Shaders.ALeafIsAsOpaqueAsTheRay- CrossesItsSurface catches that
// change. Room 11, whose floor panel stands in the nodes that straddle the floor, failed with the
// all-or-nothing clip (0.404). The diffuse cones cast as 16 rays each (the default since 2026-12-25, last;
// docs/quality.md, "The cones as rays"), the nine rooms in this order: 0.142, 0.248, 0.255, 0.241, 0.286,
// 0.159, 0.224, 0.231, 0.177 (docs/suite/sweep-2026-12-25-cone-rays.json), each within the march's bound.
constexpr HandfulBound kHandful[] = {
    {6,
     0.24},  // tuning: sun, ceiling opening, wall strip, 0.193 -> 0.183 -> 0.182 (0.204; 0.196, 0.208, 0.221)
    {9, 0.36},   // tuning: ceiling panel, 0.312 -> 0.315 -> 0.327 (0.268; 0.282, 0.334, 0.331)
    {10, 0.34},  // tuning: a strip low on the back wall, 0.287 -> 0.298 -> 0.284 (0.306; 0.326, 0.531, 0.512)
    {11, 0.37},  // tuning: floor panel, 0.320 -> 0.319 -> 0.317 (0.347; 0.404, 0.392, 0.508)
    {16, 0.50},  // tuning: a strip low on the left wall, 0.445 -> 0.426 -> 0.411 (0.420; 0.438, 0.509, 0.512)
    {18, 0.27},  // held out: sun, ceiling opening, wall strip, 0.220 -> 0.206 -> 0.197 (0.242; 0.241, 0.257,
                 // 0.299)
    {20, 0.27},  // held out: sun through a wall opening, 0.214 -> 0.221 -> 0.233 (0.261; 0.299, 0.307, 0.383)
    {22, 0.29},  // held out: wall strip, 0.242 -> 0.245 -> 0.234 (0.235; 0.255, 0.334, 0.336)
    {23, 0.27},  // held out: floor panel, 0.217 -> 0.204 -> 0.210 (0.266; 0.239, 0.269, 0.273)
};
// The target, which the sealed room and the four sealed variants meet with the default cones: 0.44 -
// 1.42 % (0.50 - 1.37 % with one wall per cone, 0.52 - 1.30 % before the wall fill; 1.84 % and 0.75 - 2.32 %
// with 6 x 60 degree cones; docs/quality.md).
constexpr double kSealedLeakBound = 0.015;

const nlohmann::json& manifest() {
    static const nlohmann::json m = [] {
        std::ifstream in(test::suiteReferenceDir() / "manifest.json");
        if (!in)
            throw std::runtime_error(
                "tests/suite/references/manifest.json is missing: run scripts/suite-references.sh");
        return nlohmann::json::parse(in);
    }();
    return m;
}

std::filesystem::path roomsDir() {
    return test::testOutputDir("suite-rooms");
}

struct RoomResult {
    std::string name, description;
    bool heldOut = false;
    double mae = 0, energy = 0;            // GPU indirect-diffuse against the reference
    double idealMae = 0, idealEnergy = 0;  // the ideal cone tracer against the reference
    double directMae = 0;                  // GPU direct-diffuse against the exact CPU image
    cpu::ImageF gpu, reference, ideal;
};

// The room at the default settings, or with the leaf model and the GI settings as given.
RoomResult measureRoom(std::uint32_t seed, voxel::LeafModel leaves = voxel::LeafModel::Blended,
                       const gi::GiSettings& gi = {}) {
    const test::SuiteRoom room = test::writeSuiteRoom(seed, roomsDir());
    const auto& entry = manifest().at(room.name);
    if (entry.at("hash").get<std::string>() != std::to_string(room.hash))
        throw std::runtime_error(room.name +
                                 ": the cached reference is of another version of the room: run "
                                 "scripts/suite-references.sh");
    const scene::Scene s = scene::loadScene(room.gltf);
    const scene::Camera& cam = *s.findCamera("front");
    RoomResult r;
    r.name = room.name;
    r.description = room.description;
    r.heldOut = test::isHeldOut(seed);
    r.reference = cpu::readHdr(test::suiteReferenceDir() / (room.name + "-indirect.hdr"));
    r.ideal = cpu::readHdr(test::suiteReferenceDir() / (room.name + "-ideal.hdr"));
    frame::Renderer renderer(test::glContext().info(), s);
    renderer.octree().settings.levels = kLevels;
    renderer.octree().settings.leafModel = leaves;
    renderer.gi().settings = gi;
    r.gpu = test::renderView(renderer, cam, kPixels, kPixels, "indirect-diffuse").hdr;
    const auto direct = test::renderView(renderer, cam, kPixels, kPixels, "direct-diffuse").hdr;
    const cpu::RayTracer rt(s);
    const auto directRef =
        cpu::renderDirectDiffuse(rt, cpu::ReferenceCamera::from(cam, kPixels, kPixels), kPixels, kPixels);
    r.mae = cpu::relativeMeanAbsoluteError(r.gpu, r.reference);
    r.energy = cpu::meanValue(r.gpu) / cpu::meanValue(r.reference);
    r.idealMae = cpu::relativeMeanAbsoluteError(r.ideal, r.reference);
    r.idealEnergy = cpu::meanValue(r.ideal) / cpu::meanValue(r.reference);
    r.directMae = cpu::relativeMeanAbsoluteError(direct, directRef);
    // GPU | reference | ideal cones (indirect), then GPU | CPU direct, for people.
    const float exposure = static_cast<float>(0.18 / std::max(1e-6, cpu::meanValue(r.reference)));
    const float directExposure = static_cast<float>(0.18 / std::max(1e-6, cpu::meanValue(directRef)));
    cpu::writePng(test::testOutputDir("suite") / (room.name + ".png"),
                  cpu::sideBySide({cpu::toDisplay(r.gpu, exposure), cpu::toDisplay(r.reference, exposure),
                                   cpu::toDisplay(r.ideal, exposure), cpu::toDisplay(direct, directExposure),
                                   cpu::toDisplay(directRef, directExposure)}));
    return r;
}

// Inside the sealed room over the sun-lit outside, as tests/gpu/IndirectAccuracyTest's sealed room.
double sealedLeak(std::uint32_t seed, std::string* description = nullptr,
                  float wallMargin = gi::GiSettings{}.wallMargin) {
    const test::SuiteRoom room = test::writeSealedRoom(seed, roomsDir());
    if (description) *description = room.description;
    const scene::Scene s = scene::loadScene(room.gltf);
    frame::Renderer r(test::glContext().info(), s);
    r.octree().settings.levels = kLevels;
    r.gi().settings.wallMargin = wallMargin;
    const auto in = test::renderView(r, *s.findCamera("inside"), kPixels, kPixels, "indirect-diffuse");
    const auto out = test::renderView(r, *s.findCamera("outside"), kPixels, kPixels, "direct-diffuse");
    return cpu::meanValue(in.hdr) / cpu::meanValue(out.hdr);
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n == 0 ? 0.0 : (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
}

void printRow(const RoomResult& r) {
    std::printf("| %s | %s | %.3f | %.2f | %.3f | %.2f | %.3f | %s |\n", r.name.c_str(),
                r.heldOut ? "held-out" : "tuning", r.mae, r.energy, r.idealMae, r.idealEnergy, r.directMae,
                r.description.c_str());
    std::fflush(stdout);
}

// The diffuse cones marched (GiSettings::coneRays 0), not cast as rays: the march's own features are what
// these tests switch, and its figures what their comments quote.
gi::GiSettings marched(gi::GiSettings s = {}) {
    s.coneRays = 0;
    return s;
}

// Room `seed` with the default march against the march `without` one change: the defaults' relative MAE
// lower by more than `mae`, their energy higher by more than `energy`.
void expectTheMarchGains(std::uint32_t seed, const gi::GiSettings& without, double mae, double energy) {
    const RoomResult before = measureRoom(seed, voxel::LeafModel::Blended, marched(without));
    const RoomResult now = measureRoom(seed, voxel::LeafModel::Blended, marched());
    printRow(before);
    printRow(now);
    EXPECT_LT(now.mae, before.mae - mae);
    EXPECT_GT(now.energy, before.energy + energy);
}

}  // namespace

class RoomSuite : public test::GpuTest {};

// The cache is what the generator and the reference tool make today: same rooms (file hash), two references
// of each differ by at most 0.03, and the ideal cone image was traced with today's default cones and rays.
TEST_F(RoomSuite, CachedReferencesMatchTheGenerator) {
    for (std::uint32_t seed = 1; seed <= test::kSuiteRooms; ++seed) {
        const test::SuiteRoom room = test::writeSuiteRoom(seed, roomsDir());
        ASSERT_TRUE(manifest().contains(room.name)) << room.name << " has no cached reference";
        const auto& e = manifest().at(room.name);
        EXPECT_EQ(e.at("hash").get<std::string>(), std::to_string(room.hash))
            << room.name << ": stale reference, run scripts/suite-references.sh";
        EXPECT_LE(e.at("seed_difference").get<double>(), 0.03) << room.name;
        EXPECT_TRUE(std::filesystem::exists(test::suiteReferenceDir() / (room.name + "-indirect.hdr")));
        EXPECT_TRUE(std::filesystem::exists(test::suiteReferenceDir() / (room.name + "-ideal.hdr")));
        const gi::GiSettings defaults;
        EXPECT_EQ(e.at("ideal").at("cones").get<int>(), defaults.coneCount)
            << room.name << ": ideal image of other cones, run scripts/suite-references.sh";
        EXPECT_EQ(e.at("ideal").at("aperture_deg").get<float>(), defaults.apertureDeg) << room.name;
        EXPECT_EQ(e.at("ideal").at("rays_per_cone").get<int>(), test::kSuiteIdealRaysPerCone) << room.name;
    }
}

// A few rooms of each half within bounds a regression would break: the figures measured when the suite was
// made plus a margin, not the targets (median 0.22, max 0.30 on the held-out half), which the tracer
// does not meet yet (docs/quality.md says by how much).
TEST_F(RoomSuite, HandfulOfRooms) {
    for (const HandfulBound b : kHandful) {
        const RoomResult r = measureRoom(b.seed);
        printRow(r);
        EXPECT_LE(r.mae, b.mae) << r.name;
        EXPECT_GT(r.energy, 0.5) << r.name;
        EXPECT_LT(r.energy, 1.5) << r.name;
        EXPECT_LE(r.directMae, 0.05) << r.name << " direct-diffuse";
    }
}

TEST_F(RoomSuite, SealedVariantsDoNotLeak) {
    for (int k = 0; k < test::kSuiteSealedRooms; k += 2) {  // two of the four in CI; the sweep has all
        std::string what;
        const double leak = sealedLeak(test::kSuiteFirstSealedSeed + static_cast<std::uint32_t>(k), &what);
        std::printf("sealed-%u leak %.2f %% (%s)\n", test::kSuiteFirstSealedSeed + k, 100.0 * leak,
                    what.c_str());
        EXPECT_LE(leak, kSealedLeakBound) << what;
    }
}

// A setting compiled into the trace program (SVOGI_ENTRY_SIDE, SVOGI_LEVEL_BLEND) switches its variant in a
// running renderer, as the panel does: off and back on give the images of renderers started that way.
static void expectTheTraceVariantSwitches(std::uint32_t seed, bool gi::GiSettings::*setting) {
    const test::SuiteRoom room = test::writeSuiteRoom(seed, roomsDir());
    const scene::Scene s = scene::loadScene(room.gltf);
    const scene::Camera& cam = *s.findCamera("front");
    const auto render = [&](frame::Renderer& r) {
        return test::renderView(r, cam, 64, 64, "indirect-diffuse").hdr.rgba;
    };
    frame::Renderer fresh(test::glContext().info(), s), switched(test::glContext().info(), s);
    for (frame::Renderer* r : {&fresh, &switched}) r->octree().settings.levels = kLevels;
    const auto on = render(switched);
    switched.gi().settings.*setting = false;
    const auto off = render(switched);
    switched.gi().settings.*setting = true;
    EXPECT_EQ(render(switched), on);
    fresh.gi().settings.*setting = false;
    EXPECT_EQ(render(fresh), off);
    EXPECT_NE(on, off);
}

TEST_F(RoomSuite, TheEntrySideTestSwitchesInARunningRenderer) {
    expectTheTraceVariantSwitches(14, &gi::GiSettings::entrySide);
}

TEST_F(RoomSuite, TheLevelBlendSwitchesInARunningRenderer) {
    expectTheTraceVariantSwitches(3, &gi::GiSettings::levelBlend);
}

// Cones that end where their axis meets a wall, without the default margin past it, meet the leak
// target in every sealed variant (docs/quality.md: 0.37-1.36 % against 0.75-2.31 %, the suite's tuning half
// darker, median 0.425 against 0.398), so the margin is a setting (--wall-margin).
TEST_F(RoomSuite, NoWallMarginMeetsTheLeakTarget) {
    for (int k = 0; k < test::kSuiteSealedRooms; ++k) {
        std::string what;
        const std::uint32_t seed = test::kSuiteFirstSealedSeed + static_cast<std::uint32_t>(k);
        const double leak = sealedLeak(seed, &what, 1.0f);
        std::printf("sealed-%u leak %.2f %% with wall margin 1 (%s)\n", seed, 100.0 * leak, what.c_str());
        EXPECT_LE(leak, 0.015) << what;
    }
}

// The planar leaf model takes out much of the light that the blended one lets in from a sunlit outside
// (docs/quality.md: the suite's sunlit rooms, held out too). Tuning room-14, sun through the back wall: 0.456
// -> 0.362, energy 1.16 -> 0.93 (before the entry-side test: 0.782 -> 0.664, 1.50 -> 1.30). Blended leaves
// lit by their mean normal, as before the faces' mean irradiance (the default since 2026-12-24, which takes
// out most of the same light: the next test), so that this one sees the leaf model alone.
TEST_F(RoomSuite, PlanarLeavesLetLessSunlightThroughWalls) {
    const RoomResult blended =
        measureRoom(14, voxel::LeafModel::Blended, marched({.facesMeanIrradiance = false}));
    const RoomResult planar = measureRoom(14, voxel::LeafModel::Planar, marched());
    printRow(blended);
    printRow(planar);
    EXPECT_LT(planar.mae, blended.mae - 0.05);
    EXPECT_LT(planar.energy, blended.energy - 0.1);
    EXPECT_GT(planar.energy, 0.85);
}

// The faces' mean irradiance (--faces-mean-irradiance, on by default since 2026-12-24): a box edge's voxel
// lit by the mean of its two faces' irradiance, not by that of their normalized mean normal, which gave it
// 1.41 times their light. Tuning room-07's roof is four boxes around a sunlit opening, whose edges and seams
// shone into the room: 0.386 (energy 1.17) by the mean normal, 0.290 (1.01) by the faces' mean, with the wall
// fill off (docs/quality.md, "The faces' mean irradiance and the wall fill").
TEST_F(RoomSuite, TheFacesMeanIrradianceKeepsASunlitRoofsEdgesDark) {
    const RoomResult normal =
        measureRoom(7, voxel::LeafModel::Blended, marched({.wallFill = false, .facesMeanIrradiance = false}));
    const RoomResult faces = measureRoom(7, voxel::LeafModel::Blended, marched({.wallFill = false}));
    printRow(normal);
    printRow(faces);
    EXPECT_LT(faces.mae, normal.mae - 0.05);
    EXPECT_LT(faces.energy, normal.energy - 0.1);
    EXPECT_GT(faces.energy, 0.85);
}

// The wall fill (--wall-fill, on by default since 2026-12-24): a cone stopped at a wall takes the opacity its
// march left open from the wall itself, where it had stayed dark. Tuning room-12 (the sun through the ceiling
// and a strip low on the right wall): 0.324 (energy 0.80) without, 0.292 (0.83) with it (with one wall per
// cone: 0.311, 0.84 and 0.276, 0.87). It fails when the fill is lost. A fill that takes all the opacity left,
// counting again what the march saw, passes here (one wall per cone: 0.244, 0.94): that one the leak and
// cornell-emissive tests catch
// (IndirectAccuracy.SealedRoomDoesNotLeak: 1.65 % against 1.5 %; cornell-emissive 0.278 against 0.25, .hdr
// figures of a shader copy).
TEST_F(RoomSuite, TheWallFillGathersWhatTheMarchLeftOpen) {
    expectTheMarchGains(12, {.wallFill = false}, 0.02, 0.02);
}

// The quadrant walls (--quadrant-walls, on by default since 2026-12-25): each quarter of a cone's
// cross-section ends at its own wall, met by a ray through its footprint tap, with its own front-to-back sum.
// With one wall per cone, a cone whose axis met the block ended there and one whose axis passed beside it saw
// almost all that lies behind it: tuning room-05 (a floor panel before a block) showed the block's outline
// twelve times over, sharp, on the back wall (docs/quality.md, "The quadrant walls"): 0.295 (energy 0.89)
// with one wall, 0.273 (0.95) with the quadrants'. It fails when the quadrants share the axis' wall (0.286,
// 0.93) or take one wall fill sample at the cone's axis (0.284, 0.97): shader copies, measured.
TEST_F(RoomSuite, TheQuadrantWallsSoftenTheOutlinesOfBlocks) {
    expectTheMarchGains(5, {.quadrantWalls = false}, 0.015, 0.03);
}

// Cones march as far as the cube's diagonal (--max-distance 0), which no chord of the cube exceeds. They
// stopped at its side until 2026-12-25: a tilted cone crossing the room (the back wall's towards the sunlit
// floor and ceiling by the opening) ended before what it was to see. Tuning room-08, sun through the back
// wall: 0.300 (energy 0.91) with the side, 0.285 (0.94) with the diagonal; its back wall, where the light
// was missing, 0.151 -> 0.138 of the MAE (docs/quality.md, "The cones' reach").
TEST_F(RoomSuite, TheConesReachAcrossTheCube) {
    const scene::Scene room = scene::loadScene(test::writeSuiteRoom(8, roomsDir()).gltf);
    const float side = octree::Grid::around(room.bounds, kLevels).side;
    expectTheMarchGains(8, {.maxDistance = side}, 0.008, 0.015);
}

// The same surfaces in more triangles give the same light: a leaf's coverage is the sum of its fragments'
// shares (gpu::leafCoverage), not their mean, which made a surface cut into several triangles inside a voxel
// partly transparent. Tuning room-07 with every box face cut into 8 x 8 quads (64 times the triangles): its
// indirect light is 0.935 of the whole room's, the two images 0.071 apart; with the mean, 0.733 and 0.269.
TEST_F(RoomSuite, MoreTrianglesForTheSameSurfacesLeaveTheLightAlone) {
    const auto indirect = [](int split) {
        const scene::Scene s = scene::loadScene(test::writeSuiteRoom(7, roomsDir(), split).gltf);
        frame::Renderer renderer(test::glContext().info(), s);
        renderer.octree().settings.levels = kLevels;
        return test::renderView(renderer, *s.findCamera("front"), kPixels, kPixels, "indirect-diffuse").hdr;
    };
    const cpu::ImageF whole = indirect(1), split = indirect(8);
    const double energy = cpu::meanValue(split) / cpu::meanValue(whole);
    const double mae = cpu::relativeMeanAbsoluteError(split, whole);
    std::printf("room-07 in 64 times the triangles: indirect energy x %.3f, %.3f relative MAE apart\n",
                energy, mae);
    EXPECT_NEAR(energy, 1.0, 0.1);
    EXPECT_LT(mae, 0.15);
}

// The entry-side test keeps out the sunlit roof and outer walls that coarse nodes showed to the room's
// inside (docs/quality.md, "The entry-side test"): room-14, sun through the back wall, 1.005 -> 0.444,
// energy 1.85 -> 1.22; room-07, sun through the ceiling, 0.444 -> 0.388, energy 1.27 -> 1.17 (the default 12
// x 45 degree cones, 2026-12-24; with 6 x 60 degree ones 0.782 -> 0.447 and 0.504 -> 0.409, 2026-12-17: the
// narrower cones reach finer nodes before they meet the coarse ones that straddle the walls). It fails when
// the mipmap's near-layer bits or the tracer's use of them are wrong.
TEST_F(RoomSuite, TheEntrySideTestKeepsTheSunlitOutsideOut) {
    for (const auto& [seed, gain] : {std::pair{14u, 0.3}, {7u, 0.035}}) {
        const RoomResult without =
            measureRoom(seed, voxel::LeafModel::Blended, marched({.entrySide = false}));
        const RoomResult with = measureRoom(seed, voxel::LeafModel::Blended, marched({.entrySide = true}));
        printRow(without);
        printRow(with);
        EXPECT_LT(with.mae, without.mae - gain) << with.name;
        EXPECT_LT(with.energy, without.energy - 0.08) << with.name;
        EXPECT_GT(with.energy, 0.9) << with.name;
    }
}

// The diffuse cones cast as rays (--cone-rays, 16 by default since 2026-12-25, last): each ray ends at the
// first surface it meets and reads it at its share of the cone's width, where the march's sample mixes what
// lies at other depths within two to five cone widths (docs/quality.md, "The cones as rays"). Tuning room-14,
// sun through a small back-wall opening beside a block: 0.408 (energy 1.20) marched, 0.292 (1.14) as rays;
// room-16, a strip low on the left wall, whose floor the march's samples, lifted off it, barely see: 0.405
// (0.86) and 0.286 (1.04).
TEST_F(RoomSuite, TheConesCastAsRaysSeeWhatTheyMeet) {
    for (const auto& [seed, gain] : {std::pair{14u, 0.1}, {16u, 0.08}}) {
        const RoomResult march = measureRoom(seed, voxel::LeafModel::Blended, marched());
        const RoomResult rays = measureRoom(seed);
        printRow(march);
        printRow(rays);
        EXPECT_LT(rays.mae, march.mae - gain) << rays.name;
        EXPECT_NEAR(rays.energy, 1.0, 0.2) << rays.name;
    }
}

// The part of an emitter inside a closed object emits nothing (shaders/gi/inject.comp, docs/quality.md):
// tuning room-11, whose block stands on the floor panel and covers a third of it, 0.511 -> 0.391, energy
// 1.29 -> 0.99 (measured 2026-12-17). Room-09, whose ceiling panel lies in the open, renders the same either
// way: the test finds no enclosed emitter there, its panel's top facing the ceiling 5 mm away included.
TEST_F(RoomSuite, AnEmitterInsideABlockEmitsNothing) {
    const auto blended = voxel::LeafModel::Blended;
    const RoomResult glowing = measureRoom(11, blended, {.dropEnclosedEmitters = false});
    const RoomResult dropped = measureRoom(11, blended, {.dropEnclosedEmitters = true});
    printRow(glowing);
    printRow(dropped);
    EXPECT_LT(dropped.mae, glowing.mae - 0.08);
    EXPECT_GT(glowing.energy, 1.2);
    EXPECT_GT(dropped.energy, 0.9);
    EXPECT_LT(dropped.energy, 1.1);
    EXPECT_EQ(measureRoom(9, blended, {.dropEnclosedEmitters = false}).gpu.rgba,
              measureRoom(9, blended, {.dropEnclosedEmitters = true}).gpu.rgba);
}

TEST(RoomSuiteSweep, DISABLED_AllRooms) {
    std::vector<RoomResult> results;
    std::printf(
        "| room | half | relative MAE | energy | ideal cones MAE | ideal energy | direct MAE | room |\n");
    std::printf("| --- | --- | ---: | ---: | ---: | ---: | ---: | --- |\n");
    for (std::uint32_t seed = 1; seed <= test::kSuiteRooms; ++seed) {
        results.push_back(measureRoom(seed));
        printRow(results.back());
    }
    nlohmann::json out = nlohmann::json::object();
    for (bool held : {false, true}) {
        std::vector<double> mae, energy, ideal;
        for (const auto& r : results)
            if (r.heldOut == held) {
                mae.push_back(r.mae);
                energy.push_back(r.energy);
                ideal.push_back(r.idealMae);
            }
        const char* half = held ? "held-out" : "tuning";
        std::printf("%s: median MAE %.3f, max %.3f, median energy %.2f, ideal cones median %.3f max %.3f\n",
                    half, median(mae), *std::max_element(mae.begin(), mae.end()), median(energy),
                    median(ideal), *std::max_element(ideal.begin(), ideal.end()));
        out[half] = {{"median_mae", median(mae)},
                     {"max_mae", *std::max_element(mae.begin(), mae.end())},
                     {"median_energy", median(energy)},
                     {"ideal_median_mae", median(ideal)},
                     {"ideal_max_mae", *std::max_element(ideal.begin(), ideal.end())}};
    }
    for (const auto& r : results)
        out["rooms"][r.name] = {{"held_out", r.heldOut},
                                {"mae", r.mae},
                                {"energy", r.energy},
                                {"ideal_mae", r.idealMae},
                                {"ideal_energy", r.idealEnergy},
                                {"direct_mae", r.directMae},
                                {"description", r.description}};
    std::vector<double> leaks;
    for (int k = 0; k < test::kSuiteSealedRooms; ++k) {
        std::string what;
        const std::uint32_t seed = test::kSuiteFirstSealedSeed + static_cast<std::uint32_t>(k);
        leaks.push_back(sealedLeak(seed, &what));
        std::printf("sealed-%u leak %.2f %% (%s)\n", seed, 100.0 * leaks.back(), what.c_str());
        out["sealed"]["sealed-" + std::to_string(seed)] = {{"leak", leaks.back()}, {"description", what}};
    }
    // The worst three held-out rooms: GPU | reference | ideal cones, each at 2x, exposure from the reference.
    const auto dir = test::testOutputDir("suite");
    std::vector<const RoomResult*> held;
    for (const auto& r : results)
        if (r.heldOut) held.push_back(&r);
    std::sort(held.begin(), held.end(), [](auto* a, auto* b) { return a->mae > b->mae; });
    for (size_t k = 0; k < std::min<size_t>(3, held.size()); ++k) {
        const RoomResult& r = *held[k];
        const float exposure = static_cast<float>(0.18 / std::max(1e-6, cpu::meanValue(r.reference)));
        cpu::writePng(dir / ("worst-" + std::to_string(k + 1) + "-" + r.name + ".png"),
                      cpu::sideBySide({cpu::toDisplay(r.gpu, exposure), cpu::toDisplay(r.reference, exposure),
                                       cpu::toDisplay(r.ideal, exposure)},
                                      2));
        out["worst"].push_back(r.name);
    }
    std::ofstream(dir / "suite.json") << out.dump(1) << "\n";
    std::printf("wrote %s\n", (dir / "suite.json").c_str());
}

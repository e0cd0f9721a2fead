// The settings tables (settings/Field.h): every default is in its own range, keys and command-line names
// are unique, and the command line that the tables generate sets the fields and refuses what is out of range.
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "app/SettingsCli.h"
#include "frame/Options.h"
#include "frame/Renderer.h"
#include "render/LightingPass.h"
#include "support/GpuTest.h"
#include "voxel/VoxelDebugPass.h"

using namespace svogi;

namespace {

std::set<std::string> cliNames;  // across every table: one option each

template <class T>
void checkTable(const char* name) {
    std::set<std::string> keys;
    const T defaults{};
    settings::forEachField<T>([&](const auto& f) {
        SCOPED_TRACE(std::string(name) + "." + f.meta.key);
        EXPECT_TRUE(keys.insert(f.meta.key).second) << "duplicate key";
        EXPECT_TRUE(*f.meta.label && *f.meta.help) << "label and help";
        EXPECT_TRUE(settings::inRange(f, f.get(defaults)))
            << "default " << f.get(defaults) << " outside " << settings::rangeText(f);
        if (f.kind == settings::Kind::Choice) {
            EXPECT_GE(settings::choiceNames(f.meta).size(), 2u);
        }
        if (f.meta.cli) {
            EXPECT_TRUE(cliNames.insert(f.meta.cli).second) << "duplicate --" << f.meta.cli;
        }
    });
    EXPECT_FALSE(keys.empty());
}

// Parses `args` with the options the tables generate for FrameOptions.
frame::FrameOptions parse(std::vector<std::string> args) {
    frame::FrameOptions o;
    CLI::App cli;
    app::addSettingsOptions(&cli, o.octree, "octree");
    app::addSettingsOptions(&cli, o.gi, "gi");
    app::addSettingsOptions(&cli, o, "frame");
    app::addSettingsOptions(&cli, o.shadow, "shadow");
    app::addSettingsOptions(&cli, o.toneMap, "tone");
    std::reverse(args.begin(), args.end());
    cli.parse(args);
    return o;
}

}  // namespace

TEST(Settings, EveryTableIsConsistent) {
    cliNames.clear();
    checkTable<voxel::OctreeSettings>("octree");
    checkTable<gi::GiSettings>("gi");
    checkTable<frame::FrameOptions>("frame");
    checkTable<render::ShadowSettings>("shadow");
    checkTable<render::ToneMapSettings>("tone_map");
    checkTable<render::LightingSettings>("lighting");
    checkTable<voxel::VoxelDebugSettings>("voxel_debug");
    checkTable<frame::SunSettings>("sun");
}

TEST(Settings, TheCommandLineWritesTheFields) {
    const auto o = parse({"--resolution",
                          "128",
                          "--voxelization",
                          "thin",
                          "--gi",
                          "off",
                          "--cones",
                          "3",
                          "--aperture",
                          "45.5",
                          "--footprint",
                          "narrow",
                          "--trace",
                          "half",
                          "--max-distance",
                          "0",
                          "--shadow-resolution",
                          "512",
                          "--tone-curve",
                          "reinhard",
                          "--exposure",
                          "-2"});
    EXPECT_EQ(o.octree.levels, 7);
    EXPECT_EQ(o.octree.mode, voxel::VoxelizationMode::Thin);
    EXPECT_FALSE(o.gi.enabled);
    EXPECT_EQ(o.gi.coneCount, 3);
    EXPECT_FLOAT_EQ(o.gi.apertureDeg, 45.5f);
    EXPECT_EQ(o.gi.footprint, gi::Footprint::Narrow);
    EXPECT_EQ(o.trace, frame::TraceResolution::Half);
    EXPECT_EQ(o.gi.maxDistance, 0.0f);  // its special value
    EXPECT_EQ(o.shadow.resolution, 512);
    EXPECT_EQ(o.toneMap.op, render::ToneOperator::Reinhard);
    EXPECT_FLOAT_EQ(o.toneMap.exposureEv, -2.0f);
    const auto d = parse({});
    EXPECT_EQ(d.octree.levels, voxel::OctreeSettings{}.levels);
    EXPECT_EQ(d.gi.coneCount, gi::GiSettings{}.coneCount);
}

TEST(Settings, TheCommandLineRefusesWhatTheTableDoesNot) {
    for (const auto& bad : std::vector<std::vector<std::string>>{{"--resolution", "100"},
                                                                 {"--resolution", "4096"},
                                                                 {"--resolution", "16"},
                                                                 {"--cones", "0"},
                                                                 {"--cones", "17"},
                                                                 {"--cones", "2.5"},
                                                                 {"--aperture", "nan"},
                                                                 {"--aperture", "121"},
                                                                 {"--gi", "yes"},
                                                                 {"--footprint", "Wide"},
                                                                 {"--shadow-resolution", "300"},
                                                                 {"--max-distance", "-1"},
                                                                 {"--step-factor", "1e9"},
                                                                 {"--exposure", "11"},
                                                                 {"--cones", "3x"}}) {
        EXPECT_THROW(parse(bad), CLI::ParseError) << bad[0] << " " << bad[1];
    }
}

TEST(Settings, TheSunIsCheckedAgainstItsTable) {
    EXPECT_EQ(frame::parseSun("30,50,5"), glm::vec3(30, 50, 5));
    for (const char* bad : {"30,50", "30,50,-1", "30,95,5", "400,50,5", "30,50,1000", "a,b,c", "30,50,5,1"})
        EXPECT_THROW(frame::parseSun(bad), std::invalid_argument) << bad;
}

// `svogi view` on a software renderer takes a cheaper frame where the command line is silent, and keeps what
// it sets; `render` and `bench` (not interactive) take the settings as given.
TEST(Settings, TheSoftwarePresetLeavesWhatTheUserSet) {
    const scene::Scene s =
        scene::loadScene(std::filesystem::path(SVOGI_SOURCE_DIR) / "assets/scenes/cornell-sun.gltf");
    frame::Renderer r(test::glContext().info(), s);
    ASSERT_TRUE(r.softwareRenderer()) << "this test expects llvmpipe";
    frame::FrameOptions o;
    std::string line = frame::applyOptions(o, r, true);
    EXPECT_EQ(r.octree().settings.levels, frame::kSoftwarePreset.levels);
    EXPECT_EQ(r.gi().settings.footprint, frame::kSoftwarePreset.footprint);
    EXPECT_EQ(r.gi().settings.coneCount, frame::kSoftwarePreset.cones);
    EXPECT_FLOAT_EQ(r.gi().settings.apertureDeg, frame::kSoftwarePreset.apertureDeg);
    EXPECT_EQ(r.gi().settings.spreadFrames, frame::kSoftwarePreset.spreadFrames);
    EXPECT_EQ(r.gi().settings.levelBlend, frame::kSoftwarePreset.levelBlend);
    EXPECT_FALSE(r.gi().settings.levelBlend);
    EXPECT_EQ(r.gi().settings.coneRays, frame::kSoftwarePreset.coneRays);
    EXPECT_EQ(r.gi().settings.sampling, gi::TraceSampling::Half);
    for (const char* option : {"--trace", "--resolution", "--footprint", "--cones", "--aperture",
                               "--level-blend", "--spread", "--cone-rays"})
        EXPECT_NE(line.find(option), std::string::npos) << line;

    // An aperture the user gave is kept when the preset lowers the cone count.
    o.given = {"aperture"};
    o.gi.apertureDeg = 30.0f;
    frame::applyOptions(o, r, true);
    EXPECT_EQ(r.gi().settings.coneCount, frame::kSoftwarePreset.cones);
    EXPECT_FLOAT_EQ(r.gi().settings.apertureDeg, 30.0f);
    o.gi = gi::GiSettings{};

    o.octree.levels = 8;
    o.gi.footprint = gi::Footprint::Wide;
    o.gi.coneCount = 6;
    o.gi.spreadFrames = 1;
    o.trace = frame::TraceResolution::Full;
    o.given = {"resolution", "footprint", "cones", "trace", "spread", "level-blend", "cone-rays"};
    line = frame::applyOptions(o, r, true);
    EXPECT_TRUE(r.gi().settings.levelBlend);
    EXPECT_EQ(r.octree().settings.levels, 8);
    EXPECT_EQ(r.gi().settings.footprint, gi::Footprint::Wide);
    EXPECT_EQ(r.gi().settings.coneCount, 6);
    EXPECT_EQ(r.gi().settings.spreadFrames, 1);
    EXPECT_EQ(r.gi().settings.sampling, gi::TraceSampling::Full);
    EXPECT_EQ(line, "");

    o.given.clear();
    o.trace = frame::TraceResolution::Auto;
    EXPECT_EQ(frame::applyOptions(o, r, false), "");
    EXPECT_TRUE(r.gi().settings.levelBlend);
    EXPECT_EQ(r.octree().settings.levels, 8);
    EXPECT_EQ(r.gi().settings.coneCount, 6);
    EXPECT_EQ(r.gi().settings.spreadFrames, 1);
    EXPECT_EQ(r.gi().settings.sampling, gi::TraceSampling::Adaptive);  // the GI pass's own default
    o.trace = frame::TraceResolution::Adaptive;
    o.gi.sampling = gi::TraceSampling::Full;
    frame::applyOptions(o, r, true);
    EXPECT_EQ(r.gi().settings.sampling, gi::TraceSampling::Adaptive);
}

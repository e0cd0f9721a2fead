// The figures in docs/quality.md: indirect-diffuse error against the CPU reference and the sealed-room leak
// for several voxel resolutions and cone settings. Slow, so disabled in the suite; run it with
//   build/tests/svogi_gpu_tests --gtest_also_run_disabled_tests --gtest_filter='*QualitySweep*'
#include <gtest/gtest.h>

#include <cmath>

#include "cpu/RayTracer.h"
#include "gi/GiPass.h"
#include "support/GpuTest.h"

using namespace svogi;

namespace {
const std::filesystem::path kScenes = std::filesystem::path(SVOGI_SOURCE_DIR) / "assets/scenes";

struct Config {
    int levels, cones;
    float aperture;
};
}  // namespace

TEST(QualitySweep, DISABLED_IndirectErrorAndLeak) {
    const int N = 128;
    const Config configs[] = {{6, 6, 60}, {7, 6, 60}, {8, 6, 60}, {7, 12, 45}, {7, 16, 40}, {7, 4, 90}};
    for (const char* name : {"cornell-sun", "cornell-emissive"}) {
        const scene::Scene s = scene::loadScene(kScenes / (std::string(name) + ".gltf"));
        const scene::Camera& cam = *s.findCamera("front");
        cpu::RayTracer rt(s);
        const auto ref =
            cpu::renderIndirectDiffuse(rt, cpu::ReferenceCamera::from(cam, N, N), N, N, {1024, 1});
        for (const auto& c : configs) {
            frame::Renderer r(test::glContext().info(), s);
            r.octree().settings.levels = c.levels;
            r.gi().settings.coneCount = c.cones;
            r.gi().settings.apertureDeg = c.aperture;
            const auto out = test::renderView(r, cam, N, N, "indirect-diffuse");
            std::printf("| %s | %d^3 | %d x %.0f deg | %.3f | %.2f |\n", name, 1 << c.levels, c.cones,
                        c.aperture, cpu::relativeMeanAbsoluteError(out.hdr, ref),
                        cpu::meanValue(out.hdr) / cpu::meanValue(ref));
        }
        // The error floor of each cone set: every cone's exact mean radiance (CPU).
        for (const auto& [cones, aperture] : {std::pair{6, 60.0f}, {12, 45.0f}, {16, 40.0f}}) {
            std::vector<glm::vec4> set(static_cast<std::size_t>(cones));
            gi::GiPass::coneSet(cones, glm::radians(aperture), set.data());
            const auto ideal = cpu::renderIdealConeIndirect(rt, cpu::ReferenceCamera::from(cam, N, N), N, N,
                                                            set, glm::radians(aperture), 128);
            std::printf("| %s | ideal cones | %d x %.0f deg | %.3f | %.2f |\n", name, cones, aperture,
                        cpu::relativeMeanAbsoluteError(ideal, ref),
                        cpu::meanValue(ideal) / cpu::meanValue(ref));
        }
    }
    const scene::Scene s = scene::loadScene(kScenes / "sealed-room.gltf");
    for (const auto& c : configs) {
        frame::Renderer r(test::glContext().info(), s);
        r.octree().settings.levels = c.levels;
        r.gi().settings.coneCount = c.cones;
        r.gi().settings.apertureDeg = c.aperture;
        const auto in = test::renderView(r, *s.findCamera("inside"), N, N, "indirect-diffuse");
        const auto outside = test::renderView(r, *s.findCamera("outside"), N, N, "direct-diffuse");
        std::printf("| sealed-room leak | %d^3 | %d x %.0f deg | %.2f %% |\n", 1 << c.levels, c.cones,
                    c.aperture, 100.0 * cpu::meanValue(in.hdr) / cpu::meanValue(outside.hdr));
    }
}

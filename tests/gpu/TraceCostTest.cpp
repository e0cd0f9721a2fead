// The trace's cost counters (svogi bench --count): counting changes no pixel, and the counts mean what they
// say: every step looks nodes up, every look-up reads words, the wide footprint reads more than the narrow,
// one specular cone costs less than six diffuse ones.
#include <gtest/gtest.h>

#include <cstdio>

#include "gl/Readback.h"
#include "support/GpuTest.h"

using namespace svogi;

namespace {

struct Traced {
    cpu::ImageF diffuse, specular;
    gi::TraceCosts costs;
};

scene::Scene cornellSun() {
    return scene::loadScene(std::string(SVOGI_SOURCE_DIR) + "/assets/scenes/cornell-sun.gltf");
}
// 64^3, every pixel traced (a probe records a pixel of the full trace, and the adaptive trace would pick
// another set of pixels for each ring), the diffuse cones marched (GiSettings::coneRays 0: the probe's walls
// and steps are the march's).
void traceEveryPixel(frame::Renderer& r) {
    r.octree().settings.levels = 6;
    r.gi().settings.sampling = gi::TraceSampling::Full;
    r.gi().settings.coneRays = 0;
}

Traced trace(gi::Footprint footprint, bool counting, bool levelBlend = true, bool quadrantWalls = false) {
    const scene::Scene s = cornellSun();
    frame::Renderer r(test::glContext().info(), s);
    r.octree().settings.levels = 6;
    r.gi().settings.footprint = footprint;
    r.gi().settings.levelBlend = levelBlend;
    // The figures quoted below were counted with six 60-degree cones, the default until 2026-12-24; the
    // default twelve 45-degree cones march 383 diffuse steps per traced pixel here.
    r.gi().settings.coneCount = 6;
    r.gi().settings.apertureDeg = 60.0f;
    // And with one wall per cone: the quadrant walls, the default since 2026-12-25, march four rays to their
    // walls where this marched one (337 diffuse steps per traced pixel here, against 171).
    r.gi().settings.quadrantWalls = quadrantWalls;
    // And marched: cast as rays (the default since 2026-12-25, last), the cones take other steps.
    r.gi().settings.coneRays = 0;
    // Every pixel traced: the adaptive default (2026-12-25, later) traces another set of pixels in each
    // variant, whose counts per traced pixel would not compare.
    r.gi().settings.sampling = gi::TraceSampling::Full;
    r.gi().setCounting(counting);
    test::renderView(r, s.cameras.front(), 48, 48, "final");
    return {gl::readRgbaFloat(r.gi().diffuse()), gl::readRgbaFloat(r.gi().specular()), r.gi().lastCosts()};
}

}  // namespace

class TraceCost : public test::GpuTest {};

TEST_F(TraceCost, CountingChangesNoPixelAndTheCountsHangTogether) {
    const Traced plain = trace(gi::Footprint::Wide, false);
    const Traced counted = trace(gi::Footprint::Wide, true);
    EXPECT_EQ(plain.diffuse.rgba, counted.diffuse.rgba);
    EXPECT_EQ(plain.specular.rgba, counted.specular.rgba);
    EXPECT_EQ(plain.costs.pixels, 0u);  // nothing counted without counting
    const Traced plainQuadrants = trace(gi::Footprint::Wide, false, true, true);
    const Traced countedQuadrants = trace(gi::Footprint::Wide, true, true, true);
    EXPECT_NE(plainQuadrants.diffuse.rgba, plain.diffuse.rgba);
    EXPECT_EQ(plainQuadrants.diffuse.rgba, countedQuadrants.diffuse.rgba);
    EXPECT_EQ(plainQuadrants.specular.rgba, countedQuadrants.specular.rgba);
    // Four rays to their walls, not one: more steps, and more samples (a wall fill for each quadrant).
    EXPECT_GT(countedQuadrants.costs.diffuse.steps, 1.5 * counted.costs.diffuse.steps);
    EXPECT_GT(countedQuadrants.costs.diffuse.samples, counted.costs.diffuse.samples);

    const gi::TraceCosts& c = counted.costs;
    EXPECT_GT(c.pixels, 48u * 48u / 2);  // the room fills most of the view
    EXPECT_LE(c.pixels, 48u * 48u);
    for (const auto* k : {&c.diffuse, &c.specular}) {
        EXPECT_GT(k->steps, 1.0);
        EXPECT_GE(k->descents, k->steps);  // a step looks up 8 nodes (or skips empty ones in the axis march)
        // A look-up reads a word of the top map, then goes down at most the levels below it (a child word
        // each), then reads the node's values.
        EXPECT_GT(k->levels, 0.0);
        EXPECT_LE(k->levels, k->descents * (6 - gpu::topMapLevel(6)));
        EXPECT_GT(k->words, k->descents + k->levels);
        // Every march step takes a quadrilinear sample (four across a wide cone), and each looks up the 8
        // nodes of its coarser level that lie inside the cube (none for those outside): here at least half.
        EXPECT_GT(k->samples, 1.0);
        EXPECT_LE(k->samples, k->steps * 4.0);
        EXPECT_LE(k->samples * 4.0, k->descents);
    }
    EXPECT_DOUBLE_EQ(c.diffuse.fetches, 4.0);  // depth, normal, albedo, material
    EXPECT_DOUBLE_EQ(c.specular.fetches, 0.0);
    EXPECT_LT(c.specular.words, c.diffuse.words);

    const Traced narrow = trace(gi::Footprint::Narrow, true);
    // One sample a march step (and one where a wall met close by ends the cone), against four on wide cones.
    EXPECT_LT(narrow.costs.diffuse.samples, narrow.costs.diffuse.steps);
    EXPECT_LT(narrow.costs.diffuse.samples * 1.5, c.diffuse.samples);
    EXPECT_LT(narrow.costs.diffuse.descents, c.diffuse.descents);
    EXPECT_LT(narrow.costs.diffuse.words, c.diffuse.words);
}

// Without the level blend (--level-blend off) a sample reads the nodes of one level: the same steps and
// look-ups (the finer level's nodes came from the coarser one's tiles), fewer words (Sponza 640x360: 6,996 ->
// 4,822 per traced pixel), and a different image.
TEST_F(TraceCost, TheNearestLevelAloneReadsFewerWords) {
    const Traced blended = trace(gi::Footprint::Wide, true);
    const Traced nearest = trace(gi::Footprint::Wide, true, false);
    EXPECT_NE(blended.diffuse.rgba, nearest.diffuse.rgba);
    for (const auto& [b, n] : {std::pair{blended.costs.diffuse, nearest.costs.diffuse},
                               std::pair{blended.costs.specular, nearest.costs.specular}}) {
        // The march does not change, but for a cone that ends where its opacity saturates, which the other
        // level's opacity may move by a step (none of the six 60-degree cones here; twelve 45-degree cones:
        // 383.04 against 383.08 steps).
        EXPECT_NEAR(n.steps, b.steps, 0.001 * b.steps) << "the march does not change";
        EXPECT_NEAR(n.samples, b.samples, 0.001 * b.samples) << "nor do its samples";
        EXPECT_NEAR(n.descents, b.descents, 0.1 * b.descents);
        EXPECT_LT(n.words, 0.85 * b.words);
    }
}

// The march along each cone's axis (where it meets its first wall) skips empty nodes whole and ends once it
// has left the cube, also for the rays along a wall's normal, whose other two components are 0: cornell-sun
// at 64^3, 48x48, 125.9 diffuse steps per traced pixel; 214.8 when such rays skipped nothing and every ray
// marched on outside the cube (measured 2026-12-17). The near field's longer and side probes (2026-12-18) add
// 45 steps, probe samples (171.0; 170.7 with the leaves' coverage summed; 173.1 with the probe's leaves
// seen along it, which lets probes pass the surfaces they graze). The images are the same either way
// (the skipped steps meet nothing), which the tracer's golden tests hold.
TEST_F(TraceCost, TheAxisMarchSkipsEmptySpace) {
    const Traced counted = trace(gi::Footprint::Wide, true);
    std::printf("cornell-sun 64^3: %.1f diffuse steps, %.1f samples per traced pixel\n",
                counted.costs.diffuse.steps, counted.costs.diffuse.samples);
    EXPECT_LT(counted.costs.diffuse.steps, 200.0);
    EXPECT_GT(counted.costs.diffuse.steps, 60.0);
}

// The probe (svogi render --probe X,Y): a trace compiled to record one pixel's cones changes no pixel, and
// what it records adds up to what the pixel stores: its indirect diffuse is albedo / pi x the sum of the
// cones' weights times their radiance, its weights sum to pi, each cone's opacity lies in 0..1 and is at
// least what its near field gave it, some cone marched, and a cone whose axis met a wall says how far. It
// fails when the record and the trace part ways (another pixel, a cone recorded in another slot, the weights
// left out, the march's figures not recorded).
TEST_F(TraceCost, AProbedPixelsConesAddUpToItsLight) {
    const scene::Scene s = cornellSun();
    frame::Renderer r(test::glContext().info(), s);
    traceEveryPixel(r);
    test::renderView(r, s.cameras.front(), 48, 48, "final");
    const cpu::ImageF plain = gl::readRgbaFloat(r.gi().diffuse());
    EXPECT_FALSE(r.gi().lastProbe().has_value());
    // Pixels from the image's top left: the floor in front, the back wall, the left wall; the trace's are y
    // up.
    int walled = 0, marched = 0;
    for (const glm::ivec2 image : {glm::ivec2(24, 44), glm::ivec2(24, 20), glm::ivec2(3, 24)}) {
        r.gi().setProbe(glm::ivec2(image.x, 47 - image.y));
        test::renderView(r, s.cameras.front(), 48, 48, "final");
        const cpu::ImageF probed = gl::readRgbaFloat(r.gi().diffuse());
        EXPECT_EQ(probed.rgba, plain.rgba) << "probing changes no pixel";
        ASSERT_TRUE(r.gi().lastProbe().has_value()) << image.x << "," << image.y;
        const gi::ConeProbe& p = *r.gi().lastProbe();
        ASSERT_EQ(p.cones.size(),
                  static_cast<size_t>(r.gi().settings.coneCount) + 1);  // and the specular one
        EXPECT_TRUE(p.specularTraced);
        double weights = 0.0;
        glm::dvec3 sum(0.0);
        for (int i = 0; i < r.gi().settings.coneCount; ++i) {
            const gi::ConeProbe::Cone& c = p.cones[static_cast<size_t>(i)];
            weights += c.weight;
            sum += glm::dvec3(c.weight * c.radiance);
            EXPECT_GE(c.nearField, 0.0f);
            EXPECT_GE(c.opacity, c.nearField - 1e-6f);
            EXPECT_LE(c.opacity, 1.0f);
            EXPECT_GE(c.wallFill, 0.0f);
            EXPECT_LE(c.wallFill, c.opacity);
            EXPECT_GE(c.steps, 0);
            EXPECT_LE(c.steps, 256);
            EXPECT_NEAR(glm::length(c.direction), 1.0f, 1e-4f);
            if (c.wallDistance > 0.0f) ++walled;
            if (c.steps > 0) ++marched;
        }
        EXPECT_NEAR(weights, glm::pi<double>(), 1e-4);
        const float* stored = plain.at(image.x, image.y);
        for (int k = 0; k < 3; ++k) {
            const double expected = p.albedo[k] / glm::pi<double>() * sum[k];
            EXPECT_NEAR(p.diffuse[k], expected, 1e-6 + 1e-4 * expected) << "channel " << k;
            EXPECT_NEAR(stored[k], p.diffuse[k], 2e-3 * p.diffuse[k] + 1e-7) << "the pixel's stored light";
        }
        EXPECT_NEAR(stored[3], p.ao, 2e-3);
    }
    EXPECT_GT(walled, 0) << "inside a closed room some cone's axis meets a wall";
    EXPECT_GT(marched, 0);
}

// The probe's steps (svogi render --probe X,Y --probe-steps N): one cone's march, step by step, as the trace
// composited it. The steps recorded are the cone's own (as many as its record says it marched, up to
// kProbeSteps), their distances grow and their level falls as the cone widens, each quadrant's opacity only
// grows and stays under 1, and the quadrants' mean at the last step plus their wall fill is the cone's final
// opacity. It fails (shader copies, measured) when the steps are the next cone's or the next pixel's, when
// they are recorded before the step's samples, and when their opacities are off by a tenth.
TEST_F(TraceCost, AProbedConesStepsAddUpToItsMarch) {
    const scene::Scene s = cornellSun();
    frame::Renderer r(test::glContext().info(), s);
    traceEveryPixel(r);
    const int cones = r.gi().settings.coneCount;
    int checked = 0;
    for (const int cone : {0, 5, cones}) {               // the normal's, a tilted one, the specular one
        r.gi().setProbe(glm::ivec2(24, 47 - 20), cone);  // the back wall
        test::renderView(r, s.cameras.front(), 48, 48, "final");
        ASSERT_TRUE(r.gi().lastProbe().has_value());
        const gi::ConeProbe& p = *r.gi().lastProbe();
        ASSERT_EQ(p.stepsCone, cone);
        const gi::ConeProbe::Cone& c = p.cones[static_cast<size_t>(cone)];
        EXPECT_EQ(p.stepsMarched, c.steps);
        if (p.quadrants == 0) continue;  // its near field filled it
        ASSERT_EQ(p.quadrants, 4);
        ASSERT_EQ(p.steps.size(), static_cast<size_t>(std::min<int>(c.steps, gpu::kProbeSteps)));
        ASSERT_GE(p.steps.size(), 3u);
        for (size_t i = 0; i < p.steps.size(); ++i) {
            const gi::ConeProbe::Step& st = p.steps[i];
            EXPECT_GT(st.diameter, 0.0f);
            for (int q = 0; q < 4; ++q) {
                EXPECT_GE(st.opacity[q], 0.0f);
                EXPECT_LE(st.opacity[q], 1.0f + 1e-5f);
                EXPECT_GE(st.light[q], 0.0f);
            }
            if (i == 0) continue;
            const gi::ConeProbe::Step& before = p.steps[i - 1];
            EXPECT_GT(st.distance, before.distance) << "step " << i;
            EXPECT_LE(st.level, before.level + 1e-5f) << "step " << i;
            for (int q = 0; q < 4; ++q) EXPECT_GE(st.opacity[q], before.opacity[q] - 1e-6f) << "step " << i;
        }
        if (c.steps <= static_cast<int>(gpu::kProbeSteps)) {
            const glm::vec4 last = p.steps.back().opacity + p.quadrantFill;
            EXPECT_NEAR((last.x + last.y + last.z + last.w) / 4.0f, c.opacity, 2e-3f) << "cone " << cone;
        }
        ++checked;
    }
    EXPECT_GE(checked, 2);
    r.gi().setProbe(glm::ivec2(24, 47 - 20));  // without a cone: no steps
    test::renderView(r, s.cameras.front(), 48, 48, "final");
    ASSERT_TRUE(r.gi().lastProbe().has_value());
    EXPECT_EQ(r.gi().lastProbe()->stepsCone, -1);
    EXPECT_TRUE(r.gi().lastProbe()->steps.empty());
}

TEST_F(TraceCost, TheRingsLightAddsUpToTheWholeSets) {
    // svogi render --cone-ring: each ring's share of the indirect light, traced alone; the three add up to
    // the whole set's light, and each brings some (the sunlit floor is in every ring's view somewhere).
    const scene::Scene s = cornellSun();
    frame::Renderer r(test::glContext().info(), s);
    traceEveryPixel(r);
    ASSERT_EQ(gi::GiPass::coneRings(r.gi().settings.coneCount), 3);
    const auto diffuse = [&](std::optional<int> ring) {
        r.gi().setConeRing(ring);
        test::renderView(r, s.cameras.front(), 48, 48, "final");
        return gl::readRgbaFloat(r.gi().diffuse());
    };
    const cpu::ImageF whole = diffuse(std::nullopt);
    const cpu::ImageF rings[3] = {diffuse(0), diffuse(1), diffuse(2)};
    double total = 0.0, error = 0.0, share[3] = {0.0, 0.0, 0.0};
    for (size_t i = 0; i < whole.rgba.size(); ++i) {
        if (i % 4 == 3) continue;  // AO
        const double sum = double(rings[0].rgba[i]) + rings[1].rgba[i] + rings[2].rgba[i];
        total += whole.rgba[i];
        error += std::abs(sum - whole.rgba[i]);
        for (int k = 0; k < 3; ++k) share[k] += rings[k].rgba[i];
    }
    ASSERT_GT(total, 0.0);
    EXPECT_LT(error / total, 1e-3);  // half floats: each ring's pixel rounds by up to 2^-11 of itself
    for (int k = 0; k < 3; ++k) {
        EXPECT_GT(share[k] / total, 0.02) << "ring " << k;
        EXPECT_LT(share[k] / total, 0.9) << "ring " << k;
        std::printf("ring %d: %.3f of the light\n", k, share[k] / total);
    }
}

// Many frames leak nothing: the GL objects alive and the resident memory after a warm-up stay as they are
// (svogi render --frames 1000 is the long form, docs/robustness.md).
#include <gtest/gtest.h>

#include <fstream>

#include "support/GpuTest.h"

using namespace svogi;

namespace {

// GL names alive, by asking GL about each name below a bound (names are small integers handed out in order).
struct GlObjects {
    int buffers = 0, textures = 0, framebuffers = 0, vertexArrays = 0, programs = 0, samplers = 0,
        queries = 0;
    bool operator==(const GlObjects&) const = default;
};

GlObjects countGlObjects() {
    GlObjects c;
    for (GLuint n = 1; n < 4096; ++n) {
        c.buffers += glIsBuffer(n) ? 1 : 0;
        c.textures += glIsTexture(n) ? 1 : 0;
        c.framebuffers += glIsFramebuffer(n) ? 1 : 0;
        c.vertexArrays += glIsVertexArray(n) ? 1 : 0;
        c.programs += glIsProgram(n) ? 1 : 0;
        c.samplers += glIsSampler(n) ? 1 : 0;
        c.queries += glIsQuery(n) ? 1 : 0;
    }
    return c;
}

double residentMb() {
    std::ifstream statm("/proc/self/statm");
    long pages = 0, resident = 0;
    statm >> pages >> resident;
    return static_cast<double>(resident) * 4096.0 / 1048576.0;
}

}  // namespace

class Soak : public test::GpuTest {};

TEST_F(Soak, FramesLeakNoGlObjectsAndNoMemory) {
    const scene::Scene s =
        scene::loadScene(std::string(SVOGI_SOURCE_DIR) + "/assets/scenes/cornell-sun.gltf");
    frame::Renderer r(test::glContext().info(), s);
    r.octree().settings.levels = 6;
    const scene::Camera& cam = s.cameras.front();
    test::renderView(r, cam, 32, 32, "final", 3);  // every pass has made its targets and programs
    const GlObjects before = countGlObjects();
    const double rssBefore = residentMb();
    test::renderView(r, cam, 32, 32, "final", 40);
    const GlObjects after = countGlObjects();
    const double rssAfter = residentMb();
    EXPECT_TRUE(before == after) << "buffers " << before.buffers << " -> " << after.buffers << ", textures "
                                 << before.textures << " -> " << after.textures << ", framebuffers "
                                 << before.framebuffers << " -> " << after.framebuffers << ", programs "
                                 << before.programs << " -> " << after.programs << ", queries "
                                 << before.queries << " -> " << after.queries;
    EXPECT_GT(before.buffers, 10);  // the count sees the renderer's objects
    EXPECT_LT(rssAfter - rssBefore, 16.0)
        << "resident memory grew from " << rssBefore << " to " << rssAfter << " MB over 40 frames";
}

// Many frames leak nothing: the GL objects alive and the resident memory after a warm-up stay as they are
// (svogi render --frames 1000 is the long form, docs/robustness.md).
#include <gtest/gtest.h>

#include <fstream>

#include "support/GpuTest.h"

using namespace svogi;

namespace {

// GL names alive, by asking GL about each name in a window (names are small integers handed out in order).
struct GlObjects {
    int buffers = 0, textures = 0, framebuffers = 0, vertexArrays = 0, programs = 0, samplers = 0,
        queries = 0;
    bool operator==(const GlObjects&) const = default;
};

// The next name of each kind, taken before the renderer exists: its objects' names lie above. Mesa hands
// out names in order without reusing them soon, so after the other tests of one process (the whole binary
// run at once) they lie far above the first few thousand, where a fixed window saw none.
struct NameFloor {
    GLuint buffer = 0, texture = 0, framebuffer = 0, vertexArray = 0, program = 0, sampler = 0, query = 0;
};

NameFloor nameFloor() {
    NameFloor f;
    glGenBuffers(1, &f.buffer);
    glDeleteBuffers(1, &f.buffer);
    glGenTextures(1, &f.texture);
    glDeleteTextures(1, &f.texture);
    glGenFramebuffers(1, &f.framebuffer);
    glDeleteFramebuffers(1, &f.framebuffer);
    glGenVertexArrays(1, &f.vertexArray);
    glDeleteVertexArrays(1, &f.vertexArray);
    f.program = glCreateProgram();
    glDeleteProgram(f.program);
    glGenSamplers(1, &f.sampler);
    glDeleteSamplers(1, &f.sampler);
    glGenQueries(1, &f.query);
    glDeleteQueries(1, &f.query);
    return f;
}

GlObjects countGlObjects(const NameFloor& f) {
    constexpr GLuint kWindow = 4096;
    GlObjects c;
    for (GLuint k = 0; k < kWindow; ++k) {
        c.buffers += glIsBuffer(f.buffer + k) ? 1 : 0;
        c.textures += glIsTexture(f.texture + k) ? 1 : 0;
        c.framebuffers += glIsFramebuffer(f.framebuffer + k) ? 1 : 0;
        c.vertexArrays += glIsVertexArray(f.vertexArray + k) ? 1 : 0;
        c.programs += glIsProgram(f.program + k) ? 1 : 0;
        c.samplers += glIsSampler(f.sampler + k) ? 1 : 0;
        c.queries += glIsQuery(f.query + k) ? 1 : 0;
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
    const NameFloor floor = nameFloor();
    frame::Renderer r(test::glContext().info(), s);
    r.octree().settings.levels = 6;
    const scene::Camera& cam = s.cameras.front();
    test::renderView(r, cam, 32, 32, "final", 3);  // every pass has made its targets and programs
    const GlObjects before = countGlObjects(floor);
    const double rssBefore = residentMb();
    test::renderView(r, cam, 32, 32, "final", 40);
    const GlObjects after = countGlObjects(floor);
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

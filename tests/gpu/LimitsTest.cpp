// Resource limits hold before the work: textures shrink to the budget or the scene is refused.
#include <gtest/gtest.h>

#include "resources/SceneGpu.h"
#include "support/GltfWriter.h"
#include "support/GpuTest.h"

using namespace svogi;

namespace {
// A quad per material, each with its own small checker texture.
scene::Scene texturedScene(int materials, int size) {
    const auto dir = test::testOutputDir("limits");
    test::GltfWriter w;
    for (int i = 0; i < materials; ++i) {
        const std::string png = "tex" + std::to_string(i) + "-" + std::to_string(size) + ".png";
        test::writeCheckerPng(dir / png, size, 2, {200, 100, 50});
        test::TestMaterial m;
        m.baseColorImage = png;
        const int mat = w.addMaterial(m);
        const float x = static_cast<float>(i);
        w.addQuad({x, 0, 1}, {x + 1, 0, 1}, {x + 1, 0, 0}, {x, 0, 0}, mat);
    }
    return scene::loadScene(
        w.write(dir, "textured-" + std::to_string(materials) + "-" + std::to_string(size)));
}
}  // namespace

class Limits : public test::GpuTest {};

TEST_F(Limits, TexturesShrinkToTheBudget) {
    const scene::Scene s = texturedScene(40, 256);
    res::SceneGpuSettings settings;
    settings.textureBudgetBytes = 4u << 20;  // 40 layers of 256^2 need 13 MiB
    const res::SceneGpu gpu(s, settings);
    EXPECT_LE(gpu.textureBytes(), settings.textureBudgetBytes);
    EXPECT_GT(gpu.textureBytes(), settings.textureBudgetBytes / 8);  // shrunk by halves, not to nothing
}

TEST_F(Limits, ASceneOverTheBudgetAtTheSmallestLayerIsRefused) {
    const scene::Scene s = texturedScene(40, 128);
    res::SceneGpuSettings settings;
    settings.textureBudgetBytes = 64u << 10;  // 40 layers need 853 KiB even at 64 px
    try {
        res::SceneGpu gpu(s, settings);
        FAIL() << "the scene was accepted";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("texture budget"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find(s.path.string()), std::string::npos) << e.what();
    }
}

// Every storage-buffer and image binding that shared/interop.h names fits the context's binding points (the
// occupancy grid at 31 is the highest; GL 4.5 promises only 8, llvmpipe has 80; the pose pass reuses low
// bindings while it runs, res::ScenePose).
TEST_F(Limits, EveryBindingInTheSharedHeaderFitsTheDevice) {
    GLint ssbo = 0, images = 0;
    glGetIntegerv(GL_MAX_SHADER_STORAGE_BUFFER_BINDINGS, &ssbo);
    glGetIntegerv(GL_MAX_IMAGE_UNITS, &images);
    std::printf("storage-buffer bindings %d, image units %d\n", ssbo, images);
    for (const GLuint b :
         {gpu::kSsboOccupancy, gpu::kSsboTraceList, gpu::kSsboVoxelizeWork, gpu::kSsboTraceCounts,
          gpu::kSsboTileData, gpu::kSsboLeafEmissionSums, gpu::kSsboPoseWeights})
        EXPECT_LT(static_cast<GLint>(b), ssbo) << b;
    EXPECT_LE(static_cast<GLint>(gpu::kImageUnits), images);
}

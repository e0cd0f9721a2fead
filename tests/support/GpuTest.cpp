#include "support/GpuTest.h"

#include <cstdlib>
#include <memory>

#include "gl/Readback.h"
#include "support/GltfWriter.h"

namespace svogi::test {

platform::HeadlessContext& glContext() {
    static std::unique_ptr<platform::HeadlessContext> ctx = std::make_unique<platform::HeadlessContext>();
    return *ctx;
}

const scene::Scene& sponza() {
    static const scene::Scene s =
        scene::loadScene(std::filesystem::path(SVOGI_SOURCE_DIR) / "assets/sponza/Sponza.gltf");
    return s;
}

Rendered renderView(frame::Renderer& renderer, const scene::Camera& camera, int width, int height,
                    const std::string& viewName, int frames) {
    const auto view = frame::parseView(viewName);
    if (!view) throw std::invalid_argument("unknown view " + viewName);
    frame::FrameInput in;
    in.camera = frame::makeCameraView(camera, width, height);
    in.width = width;
    in.height = height;
    in.view = *view;
    for (int f = 0; f < frames; ++f) renderer.render(in);
    return {gl::readRgbaFloat(renderer.hdr()), gl::readRgba8(renderer.output())};
}

void expectMatchesGolden(const cpu::Image8& actual, const std::string& name, double maxMeanAbs,
                         double maxFractionOver, int threshold) {
    const std::filesystem::path golden = std::filesystem::path(SVOGI_GOLDEN_DIR) / (name + ".png");
    const char* update = std::getenv("SVOGI_UPDATE_GOLDENS");
    if (update && std::string(update) == "1") {
        cpu::writePng(golden, actual);
        std::printf("updated golden %s\n", golden.string().c_str());
        return;
    }
    ASSERT_TRUE(std::filesystem::exists(golden))
        << golden << " is missing; create it with scripts/update-goldens.sh";
    const cpu::Image8 expected = cpu::readPng(golden);
    ASSERT_EQ(expected.width, actual.width);
    ASSERT_EQ(expected.height, actual.height);
    const cpu::ImageDiff d = cpu::compareImages(expected, actual, threshold);
    std::printf("golden %s: mean |diff| %.4f, max %.3f, %.2f%% of pixels over %d/255\n", name.c_str(),
                d.meanAbs, d.maxAbs, 100.0 * d.fractionOver, threshold);
    if (d.meanAbs > maxMeanAbs || d.fractionOver > maxFractionOver) {
        const auto out = testOutputDir("golden");
        cpu::writePng(out / "expected" / (name + ".png"), expected);
        cpu::writePng(out / "actual" / (name + ".png"), actual);
        cpu::writePng(out / "diff" / (name + ".png"), d.visual);
        ADD_FAILURE() << "golden " << name << " differs: mean " << d.meanAbs << " (max " << maxMeanAbs
                      << "), " << d.fractionOver << " of pixels over threshold (max " << maxFractionOver
                      << "); see " << out.string() << "/{expected,actual,diff}/" << name << ".png";
    }
}

}  // namespace svogi::test

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}

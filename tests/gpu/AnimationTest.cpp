// A scene posed from its glTF animation (scene::LoadOptions::time, `--time`) renders as the static file of
// the same pose: assets/scenes/cornell-moving.gltf (a box on a path, a turning sun) at 0.6 s and 1.5 s
// against cornell-moving-at-0.6.gltf and -at-1.5.gltf, GPU views and the CPU reference.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <fstream>

#include "cpu/RayTracer.h"
#include "support/GltfWriter.h"
#include "support/GpuTest.h"

using namespace svogi;

namespace {
const std::filesystem::path kScenes = std::filesystem::path(SVOGI_SOURCE_DIR) / "assets/scenes";
constexpr int kPixels = 128;

cpu::ImageF gpuView(const scene::Scene& s, const char* view) {
    frame::Renderer r(test::glContext().info(), s);
    r.octree().settings.levels = 7;
    return test::renderView(r, *s.findCamera("front"), kPixels, kPixels, view).hdr;
}
}  // namespace

class Animation : public test::GpuTest {};

TEST_F(Animation, CornellMovingPosedAtATimeRendersAsItsStaticTwin) {
    for (const char* t : {"0.6", "1.5"}) {
        SCOPED_TRACE(t);
        const scene::Scene posed = scene::loadScene(kScenes / "cornell-moving.gltf", {std::stod(t)});
        const scene::Scene twin =
            scene::loadScene(kScenes / (std::string("cornell-moving-at-") + t + ".gltf"));
        EXPECT_EQ(posed.animationCount, 1u);
        EXPECT_DOUBLE_EQ(posed.animationDuration, 2.0);
        for (const char* view : {"direct-diffuse", "indirect-diffuse"}) {
            const double mae = cpu::relativeMeanAbsoluteError(gpuView(posed, view), gpuView(twin, view));
            std::printf("cornell-moving at %s s, %s: relative MAE %.4f against the static file\n", t, view,
                        mae);
            EXPECT_LE(mae, 0.01) << view;
        }
        const cpu::RayTracer a(posed), b(twin);
        const auto cam = cpu::ReferenceCamera::from(*posed.findCamera("front"), kPixels, kPixels);
        EXPECT_LE(cpu::relativeMeanAbsoluteError(cpu::renderDirectDiffuse(a, cam, kPixels, kPixels),
                                                 cpu::renderDirectDiffuse(b, cam, kPixels, kPixels)),
                  1e-3)
            << "CPU reference";
    }
    // Not posed, the file shows its nodes' own transforms: not the pose at 0.6 s.
    const scene::Scene still = scene::loadScene(kScenes / "cornell-moving.gltf");
    const scene::Scene twin = scene::loadScene(kScenes / "cornell-moving-at-0.6.gltf");
    EXPECT_GT(
        cpu::relativeMeanAbsoluteError(gpuView(still, "indirect-diffuse"), gpuView(twin, "indirect-diffuse")),
        0.05);
}

// The scene clock on the GPU: one renderer, the scene posed at 0.6 s and then 1.5 s (scene::poseScene and
// Renderer::sceneMoved: moved vertices uploaded, the sun turned, the octree rebuilt) renders each static
// twin.
TEST_F(Animation, TheClockMovesTheSceneOnTheGpu) {
    scene::Scene s = scene::loadScene(kScenes / "cornell-moving.gltf");
    frame::Renderer r(test::glContext().info(), s);
    r.octree().settings.levels = 7;
    const scene::Camera cam = *s.findCamera("front");
    test::renderView(r, cam, kPixels, kPixels, "indirect-diffuse");  // the unposed file first
    for (const char* t : {"0.6", "1.5"}) {
        SCOPED_TRACE(t);
        scene::poseScene(s, std::stod(t));
        r.sceneMoved();
        const scene::Scene twin =
            scene::loadScene(kScenes / (std::string("cornell-moving-at-") + t + ".gltf"));
        for (const char* view : {"direct-diffuse", "indirect-diffuse"}) {
            const double mae = cpu::relativeMeanAbsoluteError(
                test::renderView(r, cam, kPixels, kPixels, view).hdr, gpuView(twin, view));
            std::printf("cornell-moving played to %s s, %s: relative MAE %.4f against the static file\n", t,
                        view, mae);
            EXPECT_LE(mae, 0.01) << view;
        }
    }
}

// Stability under motion (issue #12): the camera still, cornell-moving's box and sun moving, frames 1/30 s
// apart. For each frame t, over the pixels whose depth is the same at t - 1, t and t + 1 (the box is not on
// them: their G-buffer does not change), the mean of |I(t) - (I(t-1) + I(t+1)) / 2| relative to their mean
// indirect radiance. A light that changes smoothly in time leaves nothing; what is left is crawling and
// popping as the box crosses voxel boundaries.
namespace {
struct Stability {
    int levels = 0;
    std::vector<double> perFrame;  // frames 1 .. n-2
    double mean = 0.0, max = 0.0;
};

Stability measureStability(int levels, int frames, int pixels) {
    scene::Scene s = scene::loadScene(kScenes / "cornell-moving.gltf");
    frame::Renderer r(test::glContext().info(), s);
    r.octree().settings.levels = levels;
    const scene::Camera cam = *s.findCamera("front");
    std::vector<cpu::ImageF> indirect, depth;
    for (int f = 0; f < frames; ++f) {
        scene::poseScene(s, f / 30.0);
        r.sceneMoved();
        indirect.push_back(test::renderView(r, cam, pixels, pixels, "indirect-diffuse").hdr);
        r.gi().settings.enabled = false;  // the depth needs no octree
        depth.push_back(test::renderView(r, cam, pixels, pixels, "depth").hdr);
        r.gi().settings.enabled = true;
    }
    Stability st;
    st.levels = levels;
    for (int f = 1; f + 1 < frames; ++f) {
        double wobble = 0.0, light = 0.0;
        for (int y = 0; y < pixels; ++y)
            for (int x = 0; x < pixels; ++x) {
                const float d = depth[f].at(x, y)[0];
                if (depth[f - 1].at(x, y)[0] != d || depth[f + 1].at(x, y)[0] != d) continue;  // moved
                for (int c = 0; c < 3; ++c) {
                    const double i = indirect[f].at(x, y)[c];
                    wobble += std::abs(i - 0.5 * (indirect[f - 1].at(x, y)[c] + indirect[f + 1].at(x, y)[c]));
                    light += i;
                }
            }
        st.perFrame.push_back(light > 0.0 ? wobble / light : 0.0);
    }
    for (double v : st.perFrame) {
        st.mean += v / static_cast<double>(st.perFrame.size());
        st.max = std::max(st.max, v);
    }
    return st;
}

// A line plot of each resolution's figure over the frames (white background, one colour per line).
cpu::Image8 plotStability(const std::vector<Stability>& runs, double top) {
    cpu::Image8 img;
    img.width = 640;
    img.height = 240;
    img.rgba.assign(static_cast<size_t>(img.width) * img.height * 4, 255);
    const auto put = [&](int x, int y, glm::u8vec3 c) {
        if (x < 0 || y < 0 || x >= img.width || y >= img.height) return;
        std::uint8_t* p = &img.rgba[(static_cast<size_t>(y) * img.width + x) * 4];
        p[0] = c.x, p[1] = c.y, p[2] = c.z;
    };
    for (int x = 0; x < img.width; ++x) put(x, img.height - 11, {0, 0, 0});  // axes
    for (int y = 0; y < img.height; ++y) put(10, y, {0, 0, 0});
    for (int k = 1; k <= 4; ++k)  // grid lines at quarters of `top`
        for (int x = 10; x < img.width; x += 4)
            put(x, img.height - 11 - (img.height - 21) * k / 4, {160, 160, 160});
    const glm::u8vec3 colours[] = {{200, 40, 40}, {40, 140, 40}, {40, 60, 200}};
    for (size_t r = 0; r < runs.size(); ++r) {
        const auto& v = runs[r].perFrame;
        int lastY = -1;
        for (int x = 10; x < img.width - 10; ++x) {  // the polyline, steep segments filled column by column
            const double a =
                static_cast<double>(x - 10) / (img.width - 21) * static_cast<double>(v.size() - 1);
            const size_t i = std::min(static_cast<size_t>(a), v.size() - 2);
            const double value = v[i] + (v[i + 1] - v[i]) * (a - static_cast<double>(i));
            const int y = img.height - 11 - static_cast<int>(std::min(value / top, 1.0) * (img.height - 21));
            const int from = lastY < 0 ? y : std::min(lastY, y), to = lastY < 0 ? y : std::max(lastY, y);
            for (int yy = from - 1; yy <= to + 1; ++yy) put(x, yy, colours[r % 3]);
            lastY = y;
        }
    }
    return img;
}
}  // namespace

TEST_F(Animation, IndirectLightIsStableUnderMotion) {
    const Stability st = measureStability(6, 12, 64);
    std::printf("cornell-moving 64^3, 64x64, 12 frames: temporal wobble mean %.4f, max %.4f\n", st.mean,
                st.max);
    EXPECT_GT(st.mean, 0.0);  // something is measured: the box and the sun move
    EXPECT_LE(st.max, 0.06);  // twice today's 0.030 (docs/quality.md has the 60-frame sweep)
}

// The sweep for docs/quality.md: 60 frames at 64^3, 128^3 and 256^3 (128x128), JSON and a plot.
TEST_F(Animation, DISABLED_StabilitySweep) {
    std::vector<Stability> runs;
    nlohmann::json j;
    for (int levels : {6, 7, 8}) {
        runs.push_back(measureStability(levels, 60, 128));
        const auto& st = runs.back();
        std::printf("cornell-moving %d^3, 128x128, 60 frames: temporal wobble mean %.4f, max %.4f\n",
                    1 << levels, st.mean, st.max);
        j[std::to_string(1 << levels)] = {{"mean", st.mean}, {"max", st.max}, {"per_frame", st.perFrame}};
    }
    double top = 0.0;
    for (const auto& r : runs) top = std::max(top, r.max);
    const auto dir = test::testOutputDir("stability");
    std::ofstream(dir / "stability.json") << j.dump(2) << "\n";
    cpu::writePng(dir / "stability.png", plotStability(runs, top * 1.1));
    std::printf("wrote %s (plot top %.4f)\n", (dir / "stability.json").string().c_str(), top * 1.1);
}

// The vertices posed on the GPU (res::ScenePose, --pose gpu) are scene::poseScene's: a node animation
// (cornell-moving's box on its path), a skinned strip whose knee turns while a morph target pushes it, and
// the demo's mover (assets/demo/mover.gltf) with its skinned banner.
TEST_F(Animation, TheGpuPoseIsTheCpuPose) {
    test::SkinnedStrip strip = test::skinnedStrip();
    {  // a morph target on the skinned mesh: every corner +0.2 z at weight 1, weighted 0 -> 1 over 1 s
        auto& j = strip.w.json();
        const std::vector<float> delta(3 * strip.corners.size(), 0.0f);
        std::vector<float> dz = delta;
        for (size_t k = 0; k < strip.corners.size(); ++k) dz[3 * k + 2] = 0.2f;
        const int target = strip.w.addFloats(dz, "VEC3");
        j["accessors"][target]["min"] = {0, 0, 0.2};
        j["accessors"][target]["max"] = {0, 0, 0.2};
        j["meshes"][0]["primitives"][0]["targets"] = {{{"POSITION", target}}};
        j["meshes"][0]["weights"] = {0.0};
        strip.w.addChannel(0, "weights", {0.0f, 1.0f}, {0, 1}, "LINEAR");
    }
    const auto skinned = strip.w.write(test::testOutputDir("animation"), "skinned-morphed");
    // And the demo's object: a cube on a path, an orbiting light, a banner skinned to a swaying joint chain.
    const auto demo = std::filesystem::path(SVOGI_SOURCE_DIR) / "assets/demo/mover.gltf";
    for (const auto& file : {kScenes / "cornell-moving.gltf", skinned, demo}) {
        SCOPED_TRACE(file.filename().string());
        scene::Scene onCpu = scene::loadScene(file), onGpu = scene::loadScene(file);
        frame::Renderer r(test::glContext().info(), onGpu);
        r.octree().settings.levels = 5;
        const scene::Camera cam =
            onGpu.cameras.empty() ? scene::defaultCamera(onGpu.bounds) : onGpu.cameras[0];
        size_t moved = 0;
        for (double t : {0.3, 0.8, 1.7}) {
            SCOPED_TRACE(t);
            scene::poseScene(onCpu, t);
            scene::poseScene(onGpu, t, false);
            r.sceneMovedTo(t);
            test::renderView(r, cam, 32, 32, "final");
            std::vector<scene::Vertex> gpu(onGpu.vertices.size());
            r.sceneGpu().vertexBuffer().download(0, gpu.size() * sizeof(scene::Vertex), gpu.data());
            float worst = 0.0f;
            for (size_t i = 0; i < gpu.size(); ++i) {
                worst = std::max({worst, glm::distance(gpu[i].position, onCpu.vertices[i].position),
                                  glm::distance(gpu[i].normal, onCpu.vertices[i].normal),
                                  glm::distance(gpu[i].tangent, onCpu.vertices[i].tangent)});
                EXPECT_EQ(gpu[i].material, onCpu.vertices[i].material) << i;
                moved += glm::distance(onCpu.vertices[i].position, onGpu.vertices[i].position) > 1e-3f;
            }
            std::printf("%s at %.1f s: largest difference of a posed vertex, GPU against CPU, %.2g\n",
                        file.filename().c_str(), t, worst);
            EXPECT_LT(worst, 1e-4f);
        }
        EXPECT_GT(moved, 0u) << "the CPU copy the GPU started from was never posed: the test compares poses";
    }
}

// A scale channel that mirrors a single-sided quad (x -> -x) keeps its front face towards the camera: the
// winding is flipped with the pose (SceneGpu::updateWinding), so back-face culling and the G-buffer's
// gl_FrontFacing test still see the front. Posed on the CPU and on the GPU.
TEST_F(Animation, AMirroringAnimationKeepsFrontFaces) {
    test::GltfWriter w;
    test::TestMaterial red;
    red.baseColor = {0.9f, 0.1f, 0.1f, 1.0f};
    const int m = w.addMaterial(red);
    w.addQuad({-0.5f, -0.5f, 0}, {0.5f, -0.5f, 0}, {0.5f, 0.5f, 0}, {-0.5f, 0.5f, 0}, m);  // faces +z
    w.addCamera("front", {0, 0, 2}, {0, 0, 0}, 0.8f);
    w.addChannel(0, "scale", {0.0f, 1.0f}, {1, 1, 1, -1, 1, 1}, "STEP");
    const auto file = w.write(test::testOutputDir("animation"), "mirroring");
    for (const bool gpu : {false, true}) {
        SCOPED_TRACE(gpu ? "posed on the GPU" : "posed on the CPU");
        scene::Scene s = scene::loadScene(file);
        frame::Renderer r(test::glContext().info(), s);
        r.octree().settings.levels = 5;
        const scene::Camera cam = *s.findCamera("front");
        const auto centreRed = [&] {
            const cpu::ImageF albedo = test::renderView(r, cam, 16, 16, "albedo").hdr;
            return albedo.at(8, 8)[0];
        };
        EXPECT_NEAR(centreRed(), 0.9f, 0.05f) << "unmirrored";
        for (double t : {1.5, 0.5, 1.5}) {  // mirrored, back, mirrored again
            scene::poseScene(s, t, !gpu);
            if (gpu)
                r.sceneMovedTo(t);
            else
                r.sceneMoved();
            EXPECT_NEAR(centreRed(), 0.9f, 0.05f) << "at " << t << " s";
        }
        EXPECT_TRUE(s.rig.meshes[0].mirroredNow);
    }
}

// glTF import: the shipped scenes, Sponza's known figures, and every error path (files broken on purpose).
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>
#include <tiny_gltf.h>

#include <cstring>
#include <functional>
#include <cmath>
#include <fstream>
#include <limits>

#include "scene/Scene.h"
#include "support/GltfWriter.h"

using namespace svogi;

namespace {

const std::filesystem::path kAssets = std::filesystem::path(SVOGI_SOURCE_DIR) / "assets";

test::GltfWriter triangleScene() {
    test::GltfWriter w;
    const int m = w.addMaterial({});
    w.addTriangles({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 0}, {1, 0}, {0, 1}}, m);
    return w;
}

std::string loadError(const std::filesystem::path& p) {
    try {
        scene::loadScene(p);
    } catch (const scene::SceneError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(SceneImport, SponzaMatchesItsReadme) {
    const scene::Scene s = scene::loadScene(kAssets / "sponza/Sponza.gltf");
    EXPECT_EQ(s.triangleCount(), 262267u);
    EXPECT_EQ(s.primitiveCount, 103u);
    EXPECT_EQ(s.materials.size(), 25u);
    EXPECT_EQ(s.images.size(), 69u);
    // Node scale 0.008 applied: README world bounds.
    EXPECT_NEAR(s.bounds.min.x, -15.36757f, 2e-3f);
    EXPECT_NEAR(s.bounds.min.y, -1.01154f, 2e-3f);
    EXPECT_NEAR(s.bounds.min.z, -9.46246f, 2e-3f);
    EXPECT_NEAR(s.bounds.max.x, 14.39927f, 2e-3f);
    EXPECT_NEAR(s.bounds.max.y, 11.43602f, 2e-3f);
    EXPECT_NEAR(s.bounds.max.z, 8.84315f, 2e-3f);
    int masked = 0;
    for (const auto& m : s.materials) {
        if (m.alphaMode == scene::AlphaMode::Mask) {
            ++masked;
            EXPECT_FLOAT_EQ(m.alphaCutoff, 0.5f);
            EXPECT_TRUE(m.doubleSided);
            EXPECT_GE(m.baseColor.image, 0);
        }
    }
    EXPECT_EQ(masked, 3);
    EXPECT_TRUE(s.lights.empty());
    EXPECT_TRUE(s.warnings.empty());
    for (const auto& img : s.images) EXPECT_FALSE(img.rgba.empty()) << img.name;
    // Tangent sign survives import (58% are -1 per the README) and every normal is unit length.
    size_t negative = 0;
    for (const auto& v : s.vertices) {
        negative += v.tangent.w < 0.0f;
        ASSERT_NEAR(glm::length(v.normal), 1.0f, 1e-3f);
    }
    EXPECT_NEAR(static_cast<double>(negative) / s.vertices.size(), 0.58, 0.03);
}

TEST(SceneImport, AnalyticScenes) {
    const scene::Scene sun = scene::loadScene(kAssets / "scenes/cornell-sun.gltf");
    ASSERT_NE(sun.sun(), nullptr);
    EXPECT_FLOAT_EQ(sun.sun()->intensity, 3.0f);
    ASSERT_NE(sun.findCamera("front"), nullptr);
    EXPECT_NEAR(sun.findCamera("front")->position.z, 3.9f, 1e-5f);
    EXPECT_NEAR(glm::length(sun.sun()->direction), 1.0f, 1e-5f);
    EXPECT_LT(sun.sun()->direction.y, 0.0f);  // shining down

    const scene::Scene em = scene::loadScene(kAssets / "scenes/cornell-emissive.gltf");
    bool panel = false;
    for (const auto& m : em.materials)
        if (m.name == "panel") {
            panel = true;
            EXPECT_FLOAT_EQ(m.emissiveStrength, 20.0f);
            EXPECT_EQ(m.emissiveFactor, glm::vec3(1.0f));
        }
    EXPECT_TRUE(panel);
    const scene::Scene sealed = scene::loadScene(kAssets / "scenes/sealed-room.gltf");
    EXPECT_NE(sealed.findCamera("inside"), nullptr);
    EXPECT_NE(sealed.findCamera("outside"), nullptr);
}

TEST(SceneImport, DefaultSunOnlyWhenNothingLightsTheScene) {
    EXPECT_TRUE(scene::needsDefaultSun(scene::loadScene(kAssets / "sponza/Sponza.gltf")));
    EXPECT_FALSE(scene::needsDefaultSun(scene::loadScene(kAssets / "scenes/cornell-sun.gltf")));
    EXPECT_FALSE(
        scene::needsDefaultSun(scene::loadScene(kAssets / "scenes/cornell-emissive.gltf")));  // its panel
}

TEST(SceneImport, BinaryGlbLoadsLikeTheGltf) {
    tinygltf::TinyGLTF io;
    tinygltf::Model model;
    std::string err, warn;
    ASSERT_TRUE(io.LoadASCIIFromFile(&model, &err, &warn, (kAssets / "scenes/cornell-sun.gltf").string()))
        << err;
    const auto glb = test::testOutputDir("import") / "cornell-sun.glb";
    ASSERT_TRUE(io.WriteGltfSceneToFile(&model, glb.string(), true, true, false, true));
    const scene::Scene a = scene::loadScene(kAssets / "scenes/cornell-sun.gltf");
    const scene::Scene b = scene::loadScene(glb);
    EXPECT_EQ(a.triangleCount(), b.triangleCount());
    EXPECT_EQ(a.cameras.size(), b.cameras.size());
    ASSERT_EQ(a.lights.size(), b.lights.size());
    EXPECT_NEAR(a.bounds.max.y, b.bounds.max.y, 1e-6f);
}

TEST(SceneImport, GeneratesFlatNormalsAndTangents) {
    test::GltfWriter w;
    const int m = w.addMaterial({});
    w.addTriangles({{0, 0, 0}, {1, 0, 0}, {0, 0, -1}}, {{0, 0}, {1, 0}, {0, 1}}, m, /*withNormals=*/false);
    const scene::Scene s = scene::loadScene(w.write(test::testOutputDir("import"), "no-normals"));
    ASSERT_EQ(s.vertices.size(), 3u);
    for (const auto& v : s.vertices) {
        EXPECT_NEAR(v.normal.y, 1.0f, 1e-5f);  // counter-clockwise seen from +Y
        EXPECT_NEAR(glm::dot(glm::vec3(v.tangent), v.normal), 0.0f, 1e-5f);
        EXPECT_NEAR(v.tangent.x, 1.0f, 1e-5f);  // +U runs along +X
    }
}

TEST(SceneImport, NodeHierarchyTransformsCompose) {
    test::GltfWriter w = triangleScene();
    auto& j = w.json();
    // Parent scales by 2 and translates by (0, 10, 0); the mesh node becomes its child.
    j["nodes"].push_back({{"scale", {2, 2, 2}}, {"translation", {0, 10, 0}}, {"children", {0}}});
    j["scenes"][0]["nodes"] = {j["nodes"].size() - 1};
    const scene::Scene s = scene::loadScene(w.write(test::testOutputDir("import"), "hierarchy"));
    EXPECT_NEAR(s.bounds.max.x, 2.0f, 1e-5f);
    EXPECT_NEAR(s.bounds.min.y, 10.0f, 1e-5f);
    EXPECT_NEAR(s.bounds.max.y, 12.0f, 1e-5f);
}

TEST(SceneImport, EveryIndexType) {
    for (int type : {5121, 5123, 5125}) {
        test::GltfWriter w = triangleScene();
        auto& j = w.json();
        const int indexAccessor = j["meshes"][0]["primitives"][0]["indices"];
        const int view = j["accessors"][indexAccessor]["bufferView"];
        const size_t offset = j["bufferViews"][view]["byteOffset"];
        auto& bin = w.bin();
        const size_t elem = type == 5121 ? 1 : type == 5123 ? 2 : 4;
        bin.resize(offset + 3 * elem);
        for (size_t i = 0; i < 3; ++i)
            for (size_t b = 0; b < elem; ++b)
                bin[offset + i * elem + b] = b == 0 ? static_cast<unsigned char>(2 - i) : 0;
        j["bufferViews"][view]["byteLength"] = 3 * elem;
        j["accessors"][indexAccessor]["componentType"] = type;
        const scene::Scene s =
            scene::loadScene(w.write(test::testOutputDir("import"), "index" + std::to_string(type)));
        ASSERT_EQ(s.indices.size(), 3u) << type;
        EXPECT_EQ(s.indices[0], 2u) << type;
    }
}

TEST(SceneImport, MissingTextureWarnsAndFallsBack) {
    test::GltfWriter w;
    test::TestMaterial tm;
    tm.baseColorImage = "does-not-exist.png";
    const int m = w.addMaterial(tm);
    w.addTriangles({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 0}, {1, 0}, {0, 1}}, m);
    const scene::Scene s = scene::loadScene(w.write(test::testOutputDir("import"), "missing-texture"));
    EXPECT_EQ(s.materials[0].baseColor.image, -1);
    bool named = false;
    for (const auto& warning : s.warnings) named |= warning.find("does-not-exist.png") != std::string::npos;
    EXPECT_TRUE(named) << "a warning must name the missing texture";
}

TEST(SceneImport, UndecodableTextureWarnsAndFallsBack) {
    const auto dir = test::testOutputDir("import");
    std::ofstream(dir / "garbage.png") << "this is not a PNG file at all";
    test::GltfWriter w;
    test::TestMaterial tm;
    tm.baseColorImage = "garbage.png";
    const int m = w.addMaterial(tm);
    w.addTriangles({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 0}, {1, 0}, {0, 1}}, m);
    const scene::Scene s = scene::loadScene(w.write(dir, "garbage-texture"));
    EXPECT_EQ(s.materials[0].baseColor.image, -1);
    bool named = false;
    for (const auto& warning : s.warnings) named |= warning.find("garbage.png") != std::string::npos;
    EXPECT_TRUE(named);
}

struct BrokenCase {
    const char* name;
    void (*breakIt)(test::GltfWriter&, const std::filesystem::path& dir);
    const char* expected;  // part of the message
};

class BrokenFile : public ::testing::TestWithParam<BrokenCase> {};

TEST_P(BrokenFile, GivesAClearErrorNamingTheFile) {
    const auto dir = test::testOutputDir("import/broken");
    test::GltfWriter w = triangleScene();
    GetParam().breakIt(w, dir);
    std::filesystem::path path = dir / (std::string(GetParam().name) + ".gltf");
    if (!std::filesystem::exists(path)) path = w.write(dir, GetParam().name);
    const std::string error = loadError(path);
    ASSERT_FALSE(error.empty()) << "loading must fail";
    EXPECT_NE(error.find(path.string()), std::string::npos) << error;
    EXPECT_NE(error.find(GetParam().expected), std::string::npos) << error;
    EXPECT_EQ(error.find('\n'), std::string::npos) << "one line: " << error;
}

INSTANTIATE_TEST_SUITE_P(Errors, BrokenFile,
                         ::testing::
                             Values(
                                 BrokenCase{"malformed-json",
                                            [](test::GltfWriter&, const std::filesystem::path& d) {
                                                std::ofstream(d / "malformed-json.gltf")
                                                    << "{ \"asset\": { \"version\": \"2.0\" ";
                                            },
                                            "parse"},
                                 BrokenCase{"accessor-out-of-range",
                                            [](test::GltfWriter& w, const std::filesystem::path&) {
                                                w.json()["accessors"][0]["count"] = 1000;
                                            },
                                            "out of range"},
                                 BrokenCase{"index-out-of-range",
                                            [](test::GltfWriter& w, const std::filesystem::path&) {
                                                const int ia =
                                                    w.json()["meshes"][0]["primitives"][0]["indices"];
                                                const int view = w.json()["accessors"][ia]["bufferView"];
                                                const size_t off =
                                                    w.json()["bufferViews"][view]["byteOffset"];
                                                w.bin()[off] = 200;  // index 200 of 3 vertices
                                            },
                                            "index 200"},
                                 BrokenCase{"unsupported-required-extension",
                                            [](test::GltfWriter& w, const std::filesystem::path&) {
                                                w.json()["extensionsUsed"] = {"KHR_draco_mesh_compression"};
                                                w.json()["extensionsRequired"] = {
                                                    "KHR_draco_mesh_compression"};
                                            },
                                            "KHR_draco_mesh_compression"},
                                 BrokenCase{
                                     "missing-accessor",
                                     [](test::GltfWriter& w, const std::filesystem::path&) {
                                         w.json()["meshes"][0]["primitives"][0]["attributes"]["POSITION"] =
                                             42;
                                     },
                                     "accessor 42"},
                                 BrokenCase{"truncated-buffer",
                                            [](test::GltfWriter& w, const std::filesystem::path&) {
                                                w.bin().resize(8);
                                            },
                                            "buffer"},
                                 BrokenCase{"bad-material",
                                            [](test::GltfWriter& w, const std::filesystem::path&) {
                                                w.json()["meshes"][0]["primitives"][0]["material"] = 7;
                                            },
                                            "material 7"},
                                 BrokenCase{"node-cycle",
                                            [](test::GltfWriter& w, const std::filesystem::path&) {
                                                w.json()["nodes"][0]["children"] = {0};
                                            },
                                            "cycle"},
                                 BrokenCase{"nan-position",
                                            [](test::GltfWriter& w, const std::filesystem::path&) {
                                                const int view = w.json()["accessors"][0]["bufferView"];
                                                const size_t off =
                                                    w.json()["bufferViews"][view]["byteOffset"];
                                                const float nan = std::numeric_limits<float>::quiet_NaN();
                                                std::memcpy(w.bin().data() + off + 4, &nan, 4);
                                            },
                                            "not a finite number"},
                                 BrokenCase{"no-triangles",
                                            [](test::GltfWriter& w, const std::filesystem::path&) {
                                                w.json()["scenes"][0]["nodes"] = nlohmann::json::array();
                                            },
                                            "no triangles"},
                                 // Hostile input (issue: hostile input): arithmetic that would wrap, graphs
                                 // that are no trees, values outside the specification's ranges. Each was a
                                 // signal, a hang or a wrong image once.
                                 BrokenCase{
                                     "buffer-view-offset-wraps",
                                     [](test::GltfWriter& w, const std::filesystem::path&) {
                                         w.json()["bufferViews"][0]["byteOffset"] =
                                             18446744073709551600ull;  // 2^64 - 16
                                     },
                                     "out of range of buffers[0]"},
                                 BrokenCase{"accessor-offset-wraps",
                                            [](test::GltfWriter& w, const std::filesystem::path&) {
                                                w.json()["accessors"][0]["byteOffset"] =
                                                    18446744073709551604ull;  // 2^64 - 12
                                            },
                                            "out of range of bufferViews"},
                                 BrokenCase{"accessor-count-wraps",
                                            [](test::GltfWriter& w, const std::filesystem::path&) {
                                                w.json()["accessors"][0]["count"] =
                                                    1537228672809129302ull;  // x 12 wraps
                                            },
                                            "out of range"},
                                 BrokenCase{
                                     "node-with-two-parents",
                                     [](test::GltfWriter& w, const std::filesystem::path&) {
                                         auto& nodes = w.json()["nodes"];
                                         nodes.push_back({{"name", "a"}, {"children", {nodes.size() + 2}}});
                                         nodes.push_back({{"name", "b"}, {"children", {nodes.size() + 1}}});
                                         nodes.push_back({{"name", "shared"}});
                                     },
                                     "has two parents"},
                                 BrokenCase{
                                     "shared-children-ladder",  // exponential to walk if sharing were allowed
                                     [](test::GltfWriter& w, const std::filesystem::path&) {
                                         auto& nodes = w.json()["nodes"];
                                         const size_t first = nodes.size();
                                         for (size_t i = 0; i < 40; ++i)
                                             nodes.push_back({{"children", {first + i + 1, first + i + 1}}});
                                         nodes.push_back(nlohmann::json::object());
                                         w.json()["scenes"][0]["nodes"].push_back(first);
                                     },
                                     "two parents"},
                                 BrokenCase{"scene-lists-a-child",
                                            [](test::GltfWriter& w, const std::filesystem::path&) {
                                                auto& nodes = w.json()["nodes"];
                                                nodes.push_back({{"children", {0}}});
                                            },
                                            "which is a child of"},
                                 BrokenCase{"light-index-huge",
                                            [](test::GltfWriter& w, const std::filesystem::path&) {
                                                w.addSun({0, -1, 0}, 3.0f);
                                                auto& nodes = w.json()["nodes"];
                                                nodes.back()["extensions"]["KHR_lights_punctual"]["light"] =
                                                    1e20;
                                            },
                                            "not the index of a light"},
                                 BrokenCase{"negative-light-intensity",
                                            [](test::GltfWriter& w, const std::filesystem::path&) {
                                                w.addPointLight({0, 1, 0}, 10.0f);
                                                w.json()["extensions"]["KHR_lights_punctual"]["lights"][0]
                                                        ["intensity"] = -5.0;
                                            },
                                            ".intensity is -5"},
                                 BrokenCase{"light-colour-above-one",
                                            [](test::GltfWriter& w, const std::filesystem::path&) {
                                                w.addPointLight({0, 1, 0}, 10.0f);
                                                w.json()["extensions"]["KHR_lights_punctual"]["lights"][0]
                                                        ["color"] = {1.0, 2.0, 1.0};
                                            },
                                            "outside 0..1"},
                                 BrokenCase{"spot-outer-below-inner",
                                            [](test::GltfWriter& w, const std::filesystem::path&) {
                                                w.addSpotLight({0, 1, 0}, {0, -1, 0}, 10.0f, 0.6f, 0.3f);
                                            },
                                            "innerConeAngle < outerConeAngle"},
                                 BrokenCase{"negative-emissive-strength",
                                            [](test::GltfWriter& w, const std::filesystem::path&) {
                                                test::TestMaterial m;
                                                m.emissive = glm::vec3(1.0f);
                                                m.emissiveStrength = -2.0f;
                                                w.addMaterial(m);
                                            },
                                            "emissiveStrength is -2"},
                                 BrokenCase{"base-colour-above-one",
                                            [](test::GltfWriter& w, const std::filesystem::path&) {
                                                test::TestMaterial m;
                                                m.baseColor = glm::vec4(1.5f, 0.5f, 0.5f, 1.0f);
                                                w.addMaterial(m);
                                            },
                                            "baseColorFactor has 1.5"},
                                 BrokenCase{"scale-overflows-float",
                                            [](test::GltfWriter& w, const std::filesystem::path&) {
                                                w.json()["nodes"][0]["scale"] = {1e39, 1e39, 1e39};
                                            },
                                            "not finite"},
                                 BrokenCase{"sun-with-zero-scale",
                                            [](test::GltfWriter& w, const std::filesystem::path&) {
                                                w.addSun({0, -1, 0}, 3.0f);
                                                w.json()["nodes"].back()["scale"] = {0.0, 0.0, 0.0};
                                            },
                                            "without a direction"},
                                 BrokenCase{"camera-far-before-near",
                                            [](test::GltfWriter& w, const std::filesystem::path&) {
                                                w.addCamera("c", {0, 2, 2}, {0, 0, 0}, 1.0f);
                                                w.json()["cameras"][0]["perspective"]["znear"] = 1.0;
                                                w.json()["cameras"][0]["perspective"]["zfar"] = 0.5;
                                            },
                                            "zfar is 0.5"}),
                         [](const auto& info) {
                             std::string n = info.param.name;
                             std::replace(n.begin(), n.end(), '-', '_');
                             return n;
                         });

TEST(SceneImport, MissingFileAndWrongExtension) {
    EXPECT_NE(loadError("/nonexistent/scene.gltf").find("no such file"), std::string::npos);
    const auto dir = test::testOutputDir("import");
    std::ofstream(dir / "scene.obj") << "v 0 0 0\n";
    EXPECT_NE(loadError(dir / "scene.obj").find("not a glTF file"), std::string::npos);
    std::ofstream(dir / "bad.glb") << "glTF but not really";
    EXPECT_FALSE(loadError(dir / "bad.glb").empty());
}

// A 7,000-deep hierarchy (it overflowed the stack when the loader recursed) loads, and its transforms
// compose.
TEST(SceneImport, DeepHierarchyLoads) {
    test::GltfWriter w = triangleScene();
    auto& nodes = w.json()["nodes"];
    const size_t first = nodes.size(), depth = 7000;
    for (size_t i = 0; i < depth; ++i)
        nodes.push_back({{"translation", {0.001, 0.0, 0.0}},
                         {"children", {i + 1 < depth ? first + i + 1 : 0}}});  // the last holds the mesh node
    w.json()["scenes"][0]["nodes"] = {first};
    const scene::Scene s = scene::loadScene(w.write(test::testOutputDir("import"), "deep"));
    ASSERT_FALSE(s.vertices.empty());
    EXPECT_NEAR(s.bounds.min.x, 7.0f, 0.01f);  // 7000 x 1 mm
}

// glTF animations posed at LoadOptions::time (the CPU reference of a pose): each interpolation against its
// definition in the specification, clamping outside the keys, and the malformed cases as one-line errors.
namespace {
// A unit triangle on node 0; `channel` adds its animation.
glm::vec3 posedCorner(const std::function<void(test::GltfWriter&)>& channel, double time, int corner = 1) {
    test::GltfWriter w = triangleScene();
    channel(w);
    const auto file = w.write(test::testOutputDir("import"), "animated");
    const scene::Scene s = scene::loadScene(file, {time});
    return s.vertices[static_cast<size_t>(corner)].position;
}
}  // namespace

TEST(SceneImport, AnimationsPoseTheNodesAtTheGivenTime) {
    const auto linear = [](test::GltfWriter& w) {
        w.addChannel(0, "translation", {1.0f, 3.0f}, {0, 0, 0, 4, 2, 0}, "LINEAR");
    };
    // Corner 1 is (1, 0, 0) in the node's frame.
    EXPECT_NEAR(glm::distance(posedCorner(linear, 2.0), glm::vec3(3, 1, 0)), 0.0f, 1e-5f);  // halfway
    EXPECT_NEAR(glm::distance(posedCorner(linear, 0.0), glm::vec3(1, 0, 0)), 0.0f,
                1e-5f);  // before: first key
    EXPECT_NEAR(glm::distance(posedCorner(linear, 9.0), glm::vec3(5, 2, 0)), 0.0f, 1e-5f);  // after: last key
    const auto step = [](test::GltfWriter& w) {
        w.addChannel(0, "translation", {0.0f, 1.0f, 2.0f}, {0, 0, 0, 1, 0, 0, 2, 0, 0}, "STEP");
    };
    EXPECT_NEAR(posedCorner(step, 1.9).x, 2.0f, 1e-6f);  // holds key 1
    EXPECT_NEAR(posedCorner(step, 2.0).x, 3.0f, 1e-6f);
    // From no rotation to -90 degrees about +Z, the second key written as the negated quaternion (0, 0, h,
    // -h) (the same rotation, 270 degrees the long way round): the shorter arc makes halfway -45 degrees, not
    // +135.
    const float h = std::sqrt(0.5f);
    const auto rotate = [h](test::GltfWriter& w) {
        w.addChannel(0, "rotation", {0.0f, 1.0f}, {0, 0, 0, 1, 0, 0, h, -h}, "LINEAR");
    };
    const glm::vec3 r = posedCorner(rotate, 0.5);
    EXPECT_NEAR(r.x, std::cos(glm::radians(-45.0f)), 1e-4f);
    EXPECT_NEAR(r.y, std::sin(glm::radians(-45.0f)), 1e-4f);
    // CUBICSPLINE: in-tangent, value, out-tangent per key; keys 1 s apart at 0 and 1 (x), out-tangent 3 at
    // the first, in-tangent 0 at the second: p(s) = (2s^3 - 3s^2 + 1) 0 + (s^3 - 2s^2 + s) 3 + (-2s^3 +
    // 3s^2) 1.
    const auto cubic = [](test::GltfWriter& w) {
        w.addChannel(0, "translation", {0.0f, 1.0f}, {0, 0, 0, 0, 0, 0, 3, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0},
                     "CUBICSPLINE");
    };
    const float s = 0.25f;
    const float expected = (s * s * s - 2 * s * s + s) * 3 + (-2 * s * s * s + 3 * s * s);
    EXPECT_NEAR(posedCorner(cubic, 0.25).x, 1.0f + expected, 1e-5f);
    // Scale, and no time: the node's own transform.
    const auto scale = [](test::GltfWriter& w) { w.addChannel(0, "scale", {0.0f}, {2, 2, 2}, "LINEAR"); };
    EXPECT_NEAR(posedCorner(scale, 5.0).x, 2.0f, 1e-6f);
    test::GltfWriter w = triangleScene();
    scale(w);
    const scene::Scene still = scene::loadScene(w.write(test::testOutputDir("import"), "still"));
    EXPECT_NEAR(still.vertices[1].position.x, 1.0f, 1e-6f);
    EXPECT_EQ(still.animationCount, 1u);
}

TEST(SceneImport, MalformedAnimationsAreOneLineErrors) {
    const auto errorOf = [](const std::function<void(test::GltfWriter&)>& f) {
        test::GltfWriter w = triangleScene();
        f(w);
        const std::string e = loadError(w.write(test::testOutputDir("import"), "bad-animation"));
        EXPECT_EQ(e.find('\n'), std::string::npos) << e;
        return e;
    };
    EXPECT_NE(errorOf([](auto& w) {
                  w.addChannel(0, "translation", {1.0f, 1.0f}, {0, 0, 0, 1, 1, 1}, "LINEAR");
              }).find("times do not increase"),
              std::string::npos);
    EXPECT_NE(errorOf([](auto& w) {
                  w.addChannel(0, "translation", {0.0f, 1.0f}, {0, 0, 0}, "LINEAR");
              }).find("has 1 values, expected 2"),
              std::string::npos);
    EXPECT_NE(errorOf([](auto& w) {
                  w.addChannel(7, "translation", {0.0f}, {0, 0, 0}, "LINEAR");
              }).find("target.node 7 does not exist"),
              std::string::npos);
    EXPECT_NE(errorOf([](auto& w) {
                  w.addChannel(0, "translation", {0.0f, 1.0f}, {0, 0, 0, 1, 1, 1}, "CUBICSPLINE");
              }).find("x 3: in-tangent, value, out-tangent"),
              std::string::npos);
    EXPECT_NE(errorOf([](auto& w) {
                  w.addChannel(0, "rotation", {0.0f}, {0, 0, 0, 1}, "LINEAR");
                  w.json()["accessors"].back()["componentType"] = 5121;  // unsigned bytes, not normalized
              }).find("is not float or a normalized integer"),
              std::string::npos);
    EXPECT_NE(errorOf([](auto& w) {
                  w.addChannel(0, "translation", {0.0f}, {0, 0, 0}, "SMOOTH");
              }).find("is not LINEAR, STEP or CUBICSPLINE"),
              std::string::npos);
}

// The scene clock: scene::poseScene at time t gives what loading the file posed at t gives (vertices,
// normals, lights, cameras), for a file whose parent node moves a child mesh and for cornell-moving, whose
// box and sun move; the bounds hold every pose.
namespace {
void expectSamePose(const scene::Scene& a, const scene::Scene& b, const std::string& what) {
    ASSERT_EQ(a.vertices.size(), b.vertices.size()) << what;
    float position = 0.0f, normal = 0.0f;
    for (size_t i = 0; i < a.vertices.size(); ++i) {
        position = std::max(position, glm::distance(a.vertices[i].position, b.vertices[i].position));
        normal = std::max(normal, glm::distance(a.vertices[i].normal, b.vertices[i].normal));
    }
    EXPECT_LE(position, 1e-4f) << what;
    EXPECT_LE(normal, 1e-4f) << what;
    ASSERT_EQ(a.lights.size(), b.lights.size()) << what;
    for (size_t i = 0; i < a.lights.size(); ++i) {
        EXPECT_LE(glm::distance(a.lights[i].direction, b.lights[i].direction), 1e-5f) << what;
        EXPECT_LE(glm::distance(a.lights[i].position, b.lights[i].position), 1e-5f) << what;
    }
    ASSERT_EQ(a.cameras.size(), b.cameras.size()) << what;
    for (size_t i = 0; i < a.cameras.size(); ++i)
        EXPECT_LE(glm::distance(a.cameras[i].position, b.cameras[i].position), 1e-5f) << what;
}
}  // namespace

TEST(SceneImport, PosingAtATimeIsLoadingPosedAtIt) {
    test::GltfWriter w = triangleScene();
    auto& j = w.json();
    j["nodes"].push_back({{"translation", {0, 10, 0}}, {"children", {0}}});
    j["scenes"][0]["nodes"] = {j["nodes"].size() - 1};
    const float h = std::sqrt(0.5f);
    w.addChannel(1, "rotation", {0.0f, 2.0f}, {0, 0, 0, 1, 0, h, 0, h}, "LINEAR");  // the parent turns
    w.addChannel(1, "scale", {0.0f, 2.0f}, {0, 0, 0, 1, 1, 1, 1, 0, 0, 0, 0, 0, 3, 3, 3, 0, 0, 0},
                 "CUBICSPLINE");
    const auto file = w.write(test::testOutputDir("import"), "clock");
    scene::Scene clock = scene::loadScene(file);
    ASSERT_FALSE(clock.rig.empty());
    EXPECT_EQ(clock.rig.meshes.size(), 1u);
    for (double t : {0.0, 0.7, 1.3, 2.0, 5.0}) {
        scene::poseScene(clock, t);
        expectSamePose(clock, scene::loadScene(file, {t}), "parent-moved triangle at " + std::to_string(t));
    }

    scene::Scene moving = scene::loadScene(kAssets / "scenes/cornell-moving.gltf");
    EXPECT_EQ(moving.rig.meshes.size(), 1u);  // the box; the room stays
    EXPECT_EQ(moving.rig.lights.size(), 1u);  // the sun
    for (double t : {0.6, 1.5, 0.25}) {
        scene::poseScene(moving, t);
        const scene::Scene loaded = scene::loadScene(kAssets / "scenes/cornell-moving.gltf", {t});
        expectSamePose(moving, loaded, "cornell-moving at " + std::to_string(t));
        for (const auto& v : moving.vertices) {  // every pose lies inside the bounds
            EXPECT_TRUE(glm::all(glm::greaterThanEqual(v.position, moving.bounds.min - 1e-5f)));
            EXPECT_TRUE(glm::all(glm::lessThanEqual(v.position, moving.bounds.max + 1e-5f)));
        }
        EXPECT_EQ(loaded.bounds.min, moving.bounds.min);  // the same cube whatever the time
        EXPECT_EQ(loaded.bounds.max, moving.bounds.max);
    }
}

// Several files in one scene (--add FILE@X,Y,Z[,SCALE]): the added file's triangles, materials, lights and
// animations join, placed; its animation plays on the same clock, so posing the merged scene moves the added
// meshes exactly as posing the file alone and placing it.
TEST(SceneImport, AnAddedFileJoinsTheSceneAndItsClock) {
    scene::Scene merged = scene::loadScene(kAssets / "scenes/cornell-sun.gltf");
    const scene::Scene room = merged;
    scene::Scene mover = scene::loadScene(kAssets / "scenes/cornell-moving.gltf");
    const glm::mat4 place = glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(5, 0, -2)), glm::vec3(0.5f));
    scene::appendScene(merged, mover, place);
    EXPECT_EQ(merged.triangleCount(), room.triangleCount() + mover.triangleCount());
    EXPECT_EQ(merged.materials.size(), room.materials.size() + mover.materials.size());
    EXPECT_EQ(merged.lights.size(), room.lights.size() + mover.lights.size());
    EXPECT_EQ(merged.animationCount, 1u);
    ASSERT_EQ(merged.animations.size(), 1u);
    EXPECT_DOUBLE_EQ(merged.animations[0].duration, 2.0);  // cornell-moving's one animation, listed by name
    EXPECT_FALSE(merged.animations[0].name.empty());
    EXPECT_NEAR(merged.bounds.max.x, std::max(room.bounds.max.x, 5.0f + 0.5f * mover.bounds.max.x), 1e-4f);
    // Both files have a camera called "front": the added one is renamed so that either can be picked by name.
    ASSERT_EQ(merged.cameras.size(), 2u);
    EXPECT_EQ(merged.cameras[0].name, "front");
    EXPECT_EQ(merged.cameras[1].name, "cornell-moving:front");
    EXPECT_NEAR(glm::distance(merged.findCamera("cornell-moving:front")->position,
                              glm::vec3(place * glm::vec4(mover.cameras[0].position, 1.0f))),
                0.0f, 1e-5f);
    EXPECT_TRUE(std::any_of(merged.warnings.begin(), merged.warnings.end(), [](const std::string& w) {
        return w.find("cornell-moving:front") != std::string::npos;
    }));
    const std::uint32_t base = static_cast<std::uint32_t>(room.vertices.size());
    for (std::size_t i = 0; i < mover.indices.size(); ++i)
        ASSERT_EQ(merged.indices[room.indices.size() + i], base + mover.indices[i]);
    for (double t : {0.3, 1.5}) {
        scene::poseScene(merged, t);
        scene::poseScene(mover, t);
        float worst = 0.0f;
        for (std::size_t i = 0; i < mover.vertices.size(); ++i)
            worst = std::max(worst,
                             glm::distance(merged.vertices[base + i].position,
                                           glm::vec3(place * glm::vec4(mover.vertices[i].position, 1.0f))));
        EXPECT_LE(worst, 1e-4f) << "at " << t << " s";
        for (std::size_t i = 0; i < room.vertices.size(); ++i)  // the room does not move
            ASSERT_EQ(merged.vertices[i].position, room.vertices[i].position);
        const auto& sun = merged.lights[room.lights.size()];  // the mover's sun turns, placed
        EXPECT_LE(glm::distance(sun.direction, glm::normalize(glm::mat3(place) * mover.lights[0].direction)),
                  1e-5f);
    }
}

// Morph targets (glTF 2.0 3.7.2.2): POSITION and NORMAL deltas weighted by the node's (else the mesh's)
// weights, animated through a weights channel; loading posed at a time, and poseScene at that time, give the
// vertex the formula gives.
TEST(SceneImport, MorphTargetsFollowTheirWeights) {
    test::GltfWriter w = triangleScene();
    auto& j = w.json();
    auto& prim = j["meshes"][0]["primitives"][0];
    // Two targets: corner 1 moves +1 in y, and +2 in z.
    const int t0 = w.addFloats({0, 0, 0, 0, 1, 0, 0, 0, 0}, "VEC3");
    const int t1 = w.addFloats({0, 0, 0, 0, 0, 2, 0, 0, 0}, "VEC3");
    prim["targets"] = {{{"POSITION", t0}}, {{"POSITION", t1}}};
    // Target POSITION accessors carry their bounds (the specification requires them).
    j["accessors"][t0]["min"] = {0, 0, 0};
    j["accessors"][t0]["max"] = {0, 1, 0};
    j["accessors"][t1]["min"] = {0, 0, 0};
    j["accessors"][t1]["max"] = {0, 0, 2};
    j["meshes"][0]["weights"] = {0.5, 0.0};
    // Weights from (0, 0) at 0 s to (1, 1) at 2 s, LINEAR: one value per target per key.
    w.addChannel(0, "weights", {0.0f, 2.0f}, {0, 0, 1, 1}, "LINEAR");
    const auto file = w.write(test::testOutputDir("import"), "morph");
    const scene::Scene still = scene::loadScene(file);  // the mesh's default weights (0.5, 0)
    EXPECT_NEAR(glm::distance(still.vertices[1].position, glm::vec3(1, 0.5f, 0)), 0.0f, 1e-5f);
    EXPECT_NEAR(still.bounds.max.z, 2.0f, 1e-5f);  // the bounds hold the morphed poses too (weights 1 at 2 s)
    scene::Scene clock = scene::loadScene(file);
    for (double t : {0.5, 1.0, 3.0}) {
        const float s = static_cast<float>(std::min(t, 2.0) / 2.0);
        const glm::vec3 expected(1, s, 2 * s);
        EXPECT_NEAR(glm::distance(scene::loadScene(file, {t}).vertices[1].position, expected), 0.0f, 1e-5f)
            << t;
        scene::poseScene(clock, t);
        EXPECT_NEAR(glm::distance(clock.vertices[1].position, expected), 0.0f, 1e-5f) << t;
    }
    // A weights channel on a node whose mesh has no targets is a one-line error.
    test::GltfWriter bad = triangleScene();
    bad.addChannel(0, "weights", {0.0f}, {1}, "LINEAR");
    const std::string e = loadError(bad.write(test::testOutputDir("import"), "bad-morph"));
    EXPECT_NE(e.find("has no morph targets"), std::string::npos) << e;
}

namespace {
using test::SkinnedStrip;
using test::skinnedStrip;

// The reference pose, written out from the specification (3.7.3): the sum over the influences of
// weight / (sum of weights) x joint world x inverse bind, applied to the bind-space corner.
glm::vec3 skinnedCorner(const SkinnedStrip& s, size_t k, double t) {
    const float angle = glm::radians(90.0f) * static_cast<float>(std::clamp(t, 0.0, 1.0));
    const glm::mat4 hip(1.0f);
    const glm::mat4 knee = glm::translate(glm::mat4(1.0f), glm::vec3(0, 1, 0)) *
                           glm::rotate(glm::mat4(1.0f), angle, glm::vec3(1, 0, 0));
    const glm::mat4 joint[2] = {hip, knee * glm::translate(glm::mat4(1.0f), glm::vec3(0, -1, 0))};
    const float sum = s.weights[k].x + s.weights[k].y + s.weights[k].z + s.weights[k].w;
    glm::vec3 p(0.0f);
    for (int c = 0; c < 4; ++c)
        if (s.weights[k][c] > 0.0f)
            p += s.weights[k][c] / sum * glm::vec3(joint[s.joints[k][c]] * glm::vec4(s.corners[k], 1.0f));
    return p;
}
}  // namespace

TEST(SceneImport, SkinnedMeshesFollowTheirJoints) {
    SkinnedStrip s = skinnedStrip();
    const auto file = s.w.write(test::testOutputDir("import"), "skinned");
    scene::Scene clock = scene::loadScene(file);
    ASSERT_EQ(clock.vertices.size(), s.corners.size());
    ASSERT_EQ(clock.rig.skins.size(), 1u);
    for (double t : {0.0, 0.25, 0.5, 1.0, 2.0}) {
        SCOPED_TRACE(t);
        const scene::Scene atLoad = scene::loadScene(file, {t});
        scene::poseScene(clock, t);
        for (size_t k = 0; k < s.corners.size(); ++k) {
            const glm::vec3 expected = skinnedCorner(s, k, t);
            EXPECT_NEAR(glm::distance(atLoad.vertices[k].position, expected), 0.0f, 1e-5f) << k;
            EXPECT_NEAR(glm::distance(clock.vertices[k].position, expected), 0.0f, 1e-5f) << k;
        }
    }
    // Weights that do not sum to 1 are normalized (the specification requires the sum; files break it).
    const scene::Scene loose = scene::loadScene(
        skinnedStrip(-1, true).w.write(test::testOutputDir("import"), "skinned-unnormalized"), {0.5});
    for (size_t k = 0; k < s.corners.size(); ++k)
        EXPECT_NEAR(glm::distance(loose.vertices[k].position, skinnedCorner(s, k, 0.5)), 0.0f, 1e-5f) << k;
    // At 1 s the top row has turned with the knee: its normal, +z in the bind pose, is now -y.
    scene::poseScene(clock, 1.0);
    for (size_t k = 0; k < s.corners.size(); ++k)
        if (s.corners[k].y == 2.0f) {
            EXPECT_NEAR(glm::distance(clock.vertices[k].normal, glm::vec3(0, -1, 0)), 0.0f, 1e-5f) << k;
        }
    // Unposed, the joints' own transforms: the bind pose here, and the mesh node's x = 5 plays no part.
    const scene::Scene still = scene::loadScene(file);
    for (size_t k = 0; k < s.corners.size(); ++k)
        EXPECT_NEAR(glm::distance(still.vertices[k].position, s.corners[k]), 0.0f, 1e-5f) << k;
    // The bounds hold every pose: the top row reaches z = 1 at 1 s.
    EXPECT_NEAR(still.bounds.max.z, 1.0f, 1e-4f);

    // Added to another scene and placed (--add FILE@10,0,0), it plays on that scene's clock where it was put.
    scene::Scene merged = scene::loadScene(triangleScene().write(test::testOutputDir("import"), "skin-host"));
    const size_t base = merged.vertices.size();
    scene::appendScene(merged, scene::loadScene(file), glm::translate(glm::mat4(1.0f), glm::vec3(10, 0, 0)));
    scene::poseScene(merged, 0.5);
    for (size_t k = 0; k < s.corners.size(); ++k)
        EXPECT_NEAR(
            glm::distance(merged.vertices[base + k].position, skinnedCorner(s, k, 0.5) + glm::vec3(10, 0, 0)),
            0.0f, 1e-5f)
            << k;
}

TEST(SceneImport, BrokenSkinsAreOneLineErrors) {
    const auto broken = [](const char* name, const std::function<void(nlohmann::json&)>& breakIt) {
        SkinnedStrip s = skinnedStrip();
        breakIt(s.w.json());
        return loadError(s.w.write(test::testOutputDir("import"), name));
    };
    const std::pair<std::string, std::function<void(nlohmann::json&)>> cases[] = {
        {"refers to skin 7", [](nlohmann::json& j) { j["nodes"][0]["skin"] = 7; }},
        {"has no JOINTS_0 and WEIGHTS_0",
         [](nlohmann::json& j) { j["meshes"][0]["primitives"][0]["attributes"].erase("JOINTS_0"); }},
        {"lists node 99, which does not exist", [](nlohmann::json& j) { j["skins"][0]["joints"][1] = 99; }},
        {"twice", [](nlohmann::json& j) { j["skins"][0]["joints"][1] = j["skins"][0]["joints"][0]; }},
        {"has 2 matrices for 3 joints", [](nlohmann::json& j) { j["skins"][0]["joints"].push_back(0); }},
        {"names joint 1, but the skin has 1", [](nlohmann::json& j) { j["skins"][0]["joints"].erase(1); }},
    };
    for (const auto& [expected, breakIt] : cases) {
        const std::string e = broken("broken-skin", breakIt);
        EXPECT_NE(e.find(expected), std::string::npos) << expected << ": " << e;
        EXPECT_EQ(e.find('\n'), std::string::npos) << e;
    }
    const std::string e = loadError(skinnedStrip(3).w.write(test::testOutputDir("import"), "zero-weights"));
    EXPECT_NE(e.find("WEIGHTS_0 3 is all zero"), std::string::npos) << e;
}

#include "support/GltfWriter.h"

#include <unistd.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <stb_image_write.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <cmath>
#include <fstream>

namespace svogi::test {

GltfWriter::GltfWriter() {
    gltf_ = {{"asset", {{"version", "2.0"}}},
             {"scenes", {{{"nodes", nlohmann::json::array()}}}},
             {"scene", 0},
             {"nodes", nlohmann::json::array()},
             {"meshes", nlohmann::json::array()},
             {"accessors", nlohmann::json::array()},
             {"bufferViews", nlohmann::json::array()},
             {"materials", nlohmann::json::array()}};
}

int GltfWriter::addAccessor(const void* data, size_t bytes, size_t count, int componentType, const char* type,
                            int target, bool minMax, const glm::vec3* mn, const glm::vec3* mx) {
    while (bin_.size() % 4) bin_.push_back(0);
    const size_t offset = bin_.size();
    bin_.resize(offset + bytes);
    std::memcpy(bin_.data() + offset, data, bytes);
    const int view = static_cast<int>(gltf_["bufferViews"].size());
    gltf_["bufferViews"].push_back(
        {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}, {"target", target}});
    nlohmann::json acc = {
        {"bufferView", view}, {"componentType", componentType}, {"count", count}, {"type", type}};
    if (minMax) {
        acc["min"] = {mn->x, mn->y, mn->z};
        acc["max"] = {mx->x, mx->y, mx->z};
    }
    gltf_["accessors"].push_back(acc);
    return static_cast<int>(gltf_["accessors"].size() - 1);
}

void GltfWriter::addTriangles(const std::vector<glm::vec3>& p, const std::vector<glm::vec2>& uv, int material,
                              bool withNormals) {
    glm::vec3 mn(1e30f), mx(-1e30f);
    for (const auto& v : p) {
        mn = glm::min(mn, v);
        mx = glm::max(mx, v);
    }
    nlohmann::json attrs;
    attrs["POSITION"] = addAccessor(p.data(), p.size() * 12, p.size(), 5126, "VEC3", 34962, true, &mn, &mx);
    if (withNormals) {
        std::vector<glm::vec3> n(p.size());
        for (size_t t = 0; t + 2 < p.size(); t += 3) {
            const glm::vec3 f = glm::normalize(glm::cross(p[t + 1] - p[t], p[t + 2] - p[t]));
            n[t] = n[t + 1] = n[t + 2] = f;
        }
        attrs["NORMAL"] = addAccessor(n.data(), n.size() * 12, n.size(), 5126, "VEC3", 34962);
    }
    if (!uv.empty())
        attrs["TEXCOORD_0"] = addAccessor(uv.data(), uv.size() * 8, uv.size(), 5126, "VEC2", 34962);
    std::vector<std::uint16_t> idx(p.size());
    for (size_t i = 0; i < idx.size(); ++i) idx[i] = static_cast<std::uint16_t>(i);
    const int indices = addAccessor(idx.data(), idx.size() * 2, idx.size(), 5123, "SCALAR", 34963);
    const int mesh = static_cast<int>(gltf_["meshes"].size());
    nlohmann::json prim = {{"attributes", attrs}, {"indices", indices}, {"mode", 4}};
    if (material >= 0) prim["material"] = material;
    gltf_["meshes"].push_back({{"primitives", {prim}}});
    gltf_["nodes"].push_back({{"mesh", mesh}});
    gltf_["scenes"][0]["nodes"].push_back(gltf_["nodes"].size() - 1);
}

int GltfWriter::addFloats(const std::vector<float>& values, const char* type) {
    const size_t comps = std::string(type) == "SCALAR" ? 1 : std::string(type) == "VEC3" ? 3 : 4;
    const int acc = addAccessor(values.data(), values.size() * 4, values.size() / comps, 5126, type, 0);
    gltf_["bufferViews"].back().erase("target");
    if (comps == 1) {  // key times carry their range (the specification requires it)
        gltf_["accessors"][acc]["min"] = {*std::min_element(values.begin(), values.end())};
        gltf_["accessors"][acc]["max"] = {*std::max_element(values.begin(), values.end())};
    }
    return acc;
}

void GltfWriter::addChannel(int node, const char* path, const std::vector<float>& times,
                            const std::vector<float>& values, const char* interpolation) {
    const int in = addFloats(times, "SCALAR");
    const std::string p = path;
    const int out = addFloats(values, p == "rotation" ? "VEC4" : p == "weights" ? "SCALAR" : "VEC3");
    if (!gltf_.contains("animations"))
        gltf_["animations"] = {
            {{"samplers", nlohmann::json::array()}, {"channels", nlohmann::json::array()}}};
    auto& a = gltf_["animations"][0];
    a["samplers"].push_back({{"input", in}, {"output", out}, {"interpolation", interpolation}});
    a["channels"].push_back(
        {{"sampler", a["samplers"].size() - 1}, {"target", {{"node", node}, {"path", path}}}});
}

int GltfWriter::addSkin(int meshNode, const std::vector<int>& joints,
                        const std::vector<glm::mat4>& inverseBind,
                        const std::vector<glm::u8vec4>& vertexJoints,
                        const std::vector<glm::vec4>& vertexWeights) {
    auto& node = gltf_["nodes"][static_cast<size_t>(meshNode)];
    auto& prim = gltf_["meshes"][node["mesh"].get<size_t>()]["primitives"][0];
    prim["attributes"]["JOINTS_0"] =
        addAccessor(vertexJoints.data(), vertexJoints.size() * 4, vertexJoints.size(), 5121, "VEC4", 34962);
    prim["attributes"]["WEIGHTS_0"] = addAccessor(vertexWeights.data(), vertexWeights.size() * 16,
                                                  vertexWeights.size(), 5126, "VEC4", 34962);
    const int ibm =
        addAccessor(inverseBind.data(), inverseBind.size() * 64, inverseBind.size(), 5126, "MAT4", 0);
    gltf_["bufferViews"].back().erase("target");
    if (!gltf_.contains("skins")) gltf_["skins"] = nlohmann::json::array();
    gltf_["skins"].push_back({{"joints", joints}, {"inverseBindMatrices", ibm}});
    node["skin"] = gltf_["skins"].size() - 1;
    return static_cast<int>(gltf_["skins"].size() - 1);
}

void GltfWriter::addQuad(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, const glm::vec3& d,
                         int material) {
    addTriangles({a, b, c, a, c, d}, {{0, 0}, {1, 0}, {1, 1}, {0, 0}, {1, 1}, {0, 1}}, material);
}

int GltfWriter::addMaterial(const TestMaterial& m) {
    nlohmann::json j = {{"pbrMetallicRoughness",
                         {{"baseColorFactor", {m.baseColor.x, m.baseColor.y, m.baseColor.z, m.baseColor.w}},
                          {"metallicFactor", 0.0},
                          {"roughnessFactor", 1.0}}}};
    if (!m.baseColorImage.empty()) {
        if (!gltf_.contains("images")) {
            gltf_["images"] = nlohmann::json::array();
            gltf_["textures"] = nlohmann::json::array();
            gltf_["samplers"] = {
                {{"magFilter", 9729}, {"minFilter", 9987}, {"wrapS", 10497}, {"wrapT", 10497}}};
        }
        gltf_["images"].push_back({{"uri", m.baseColorImage}});
        gltf_["textures"].push_back({{"source", gltf_["images"].size() - 1}, {"sampler", 0}});
        j["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", gltf_["textures"].size() - 1}};
    }
    if (m.alphaMask) {
        j["alphaMode"] = "MASK";
        j["alphaCutoff"] = m.alphaCutoff;
    }
    if (m.doubleSided) j["doubleSided"] = true;
    if (m.emissive != glm::vec3(0.0f)) {
        j["emissiveFactor"] = {m.emissive.x, m.emissive.y, m.emissive.z};
        if (m.emissiveStrength != 1.0f) {
            j["extensions"]["KHR_materials_emissive_strength"] = {{"emissiveStrength", m.emissiveStrength}};
            gltf_["extensionsUsed"].push_back("KHR_materials_emissive_strength");
        }
    }
    gltf_["materials"].push_back(j);
    return static_cast<int>(gltf_["materials"].size() - 1);
}

namespace {
// Rotation that turns local -Z into `dir` (with local +Y as close to `up` as possible).
glm::quat orientTowards(const glm::vec3& dir, const glm::vec3& upHint) {
    const glm::vec3 f = glm::normalize(dir);
    const glm::vec3 up =
        std::abs(glm::dot(f, glm::normalize(upHint))) > 0.999f ? glm::vec3(0, 0, -1) : upHint;
    const glm::mat4 view = glm::lookAt(glm::vec3(0.0f), f, up);
    return glm::quat_cast(glm::mat3(glm::inverse(view)));
}
}  // namespace

void GltfWriter::addSun(const glm::vec3& direction, float lux) {
    gltf_["extensionsUsed"].push_back("KHR_lights_punctual");
    auto& lights = gltf_["extensions"]["KHR_lights_punctual"]["lights"];
    lights.push_back({{"type", "directional"}, {"color", {1, 1, 1}}, {"intensity", lux}});
    const glm::quat q = orientTowards(direction, glm::vec3(0, 1, 0));
    gltf_["nodes"].push_back({{"rotation", {q.x, q.y, q.z, q.w}},
                              {"extensions", {{"KHR_lights_punctual", {{"light", lights.size() - 1}}}}}});
    gltf_["scenes"][0]["nodes"].push_back(gltf_["nodes"].size() - 1);
}

void GltfWriter::addPointLight(const glm::vec3& position, float candela) {
    gltf_["extensionsUsed"].push_back("KHR_lights_punctual");
    auto& lights = gltf_["extensions"]["KHR_lights_punctual"]["lights"];
    lights.push_back({{"type", "point"}, {"color", {1, 1, 1}}, {"intensity", candela}});
    gltf_["nodes"].push_back({{"translation", {position.x, position.y, position.z}},
                              {"extensions", {{"KHR_lights_punctual", {{"light", lights.size() - 1}}}}}});
    gltf_["scenes"][0]["nodes"].push_back(gltf_["nodes"].size() - 1);
}

void GltfWriter::addSpotLight(const glm::vec3& position, const glm::vec3& direction, float candela,
                              float innerCone, float outerCone) {
    gltf_["extensionsUsed"].push_back("KHR_lights_punctual");
    auto& lights = gltf_["extensions"]["KHR_lights_punctual"]["lights"];
    lights.push_back({{"type", "spot"},
                      {"color", {1, 1, 1}},
                      {"intensity", candela},
                      {"spot", {{"innerConeAngle", innerCone}, {"outerConeAngle", outerCone}}}});
    const glm::quat q = orientTowards(direction, glm::vec3(0, 0, 1));
    gltf_["nodes"].push_back({{"translation", {position.x, position.y, position.z}},
                              {"rotation", {q.x, q.y, q.z, q.w}},
                              {"extensions", {{"KHR_lights_punctual", {{"light", lights.size() - 1}}}}}});
    gltf_["scenes"][0]["nodes"].push_back(gltf_["nodes"].size() - 1);
}

void GltfWriter::addCamera(const std::string& name, const glm::vec3& eye, const glm::vec3& target,
                           float yfov) {
    if (!gltf_.contains("cameras")) gltf_["cameras"] = nlohmann::json::array();
    gltf_["cameras"].push_back(
        {{"name", name},
         {"type", "perspective"},
         {"perspective", {{"yfov", yfov}, {"aspectRatio", 1.0}, {"znear", 0.05}, {"zfar", 100.0}}}});
    const glm::quat q = orientTowards(target - eye, glm::vec3(0, 1, 0));
    gltf_["nodes"].push_back({{"name", name},
                              {"camera", gltf_["cameras"].size() - 1},
                              {"translation", {eye.x, eye.y, eye.z}},
                              {"rotation", {q.x, q.y, q.z, q.w}}});
    gltf_["scenes"][0]["nodes"].push_back(gltf_["nodes"].size() - 1);
}

std::filesystem::path GltfWriter::write(const std::filesystem::path& dir, const std::string& name) {
    std::filesystem::create_directories(dir);
    nlohmann::json j = gltf_;
    j["buffers"] = {{{"uri", name + ".bin"}, {"byteLength", bin_.size()}}};
    if (j.contains("extensionsUsed")) {  // unique names
        std::vector<std::string> names = j["extensionsUsed"];
        std::sort(names.begin(), names.end());
        names.erase(std::unique(names.begin(), names.end()), names.end());
        j["extensionsUsed"] = names;
    }
    // CTest runs tests in parallel processes, and some write the same scene under the same name: each file
    // is written to a name of its own and renamed into place, so a reader never sees a half-written one.
    const auto publish = [&](const std::filesystem::path& file, const std::string& bytes) {
        auto tmp = file;
        tmp += ".tmp" + std::to_string(::getpid());
        std::ofstream(tmp, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        std::filesystem::rename(tmp, file);
    };
    publish(dir / (name + ".bin"), std::string(reinterpret_cast<const char*>(bin_.data()), bin_.size()));
    const auto path = dir / (name + ".gltf");
    publish(path, j.dump(1));
    return path;
}

void writeCheckerPng(const std::filesystem::path& file, int size, int cells, glm::u8vec3 color) {
    std::vector<unsigned char> px(static_cast<size_t>(size) * size * 4);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            unsigned char* p = &px[(static_cast<size_t>(y) * size + x) * 4];
            const bool solid = ((x * cells / size) + (y * cells / size)) % 2 == 0;
            p[0] = color.x;
            p[1] = color.y;
            p[2] = color.z;
            p[3] = solid ? 255 : 0;
        }
    std::filesystem::create_directories(file.parent_path());
    stbi_write_png(file.string().c_str(), size, size, 4, px.data(), size * 4);
}

SkinnedStrip skinnedStrip(int zeroWeights, bool unnormalized) {
    SkinnedStrip s;
    const int m = s.w.addMaterial({});
    const glm::vec3 q[6] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    for (float row : {0.0f, 1.0f})
        for (const glm::vec3& c : q) s.corners.push_back(c + glm::vec3(0, row, 0));
    std::vector<glm::vec2> uvs(s.corners.size(), glm::vec2(0.0f));
    s.w.addTriangles(s.corners, uvs, m);
    auto& j = s.w.json();
    j["nodes"][0]["translation"] = {5.0, 0.0, 0.0};
    const int hip = s.w.nodeCount();
    s.knee = hip + 1;
    j["nodes"].push_back({{"name", "hip"}, {"children", {s.knee}}});
    j["nodes"].push_back({{"name", "knee"}, {"translation", {0.0, 1.0, 0.0}}});
    j["scenes"][0]["nodes"].push_back(hip);
    for (const glm::vec3& c : s.corners) {
        if (c.y == 0.0f) {
            s.joints.push_back({0, 0, 0, 0});
            s.weights.push_back({1, 0, 0, 0});
        } else if (c.y == 1.0f) {
            s.joints.push_back({0, 1, 0, 0});
            s.weights.push_back(unnormalized ? glm::vec4(1, 1, 0, 0) : glm::vec4(0.5f, 0.5f, 0, 0));
        } else {
            s.joints.push_back({1, 0, 0, 0});
            s.weights.push_back({1, 0, 0, 0});
        }
    }
    if (zeroWeights >= 0) s.weights[static_cast<size_t>(zeroWeights)] = glm::vec4(0.0f);
    s.w.addSkin(0, {hip, s.knee}, {glm::mat4(1.0f), glm::translate(glm::mat4(1.0f), glm::vec3(0, -1, 0))},
                s.joints, s.weights);
    const float h = std::sqrt(0.5f);
    s.w.addChannel(s.knee, "rotation", {0.0f, 1.0f}, {0, 0, 0, 1, h, 0, 0, h}, "LINEAR");
    return s;
}

std::filesystem::path testOutputDir(const std::string& sub) {
    const char* env = std::getenv("SVOGI_TEST_OUTPUT");
    // The build tree's (the tests' CMake default, which scripts/validate-gltf.sh reads), else the
    // environment's.
#ifdef SVOGI_TEST_OUTPUT_DIR
    std::filesystem::path p = env ? env : SVOGI_TEST_OUTPUT_DIR;
#else
    std::filesystem::path p = env ? env : std::filesystem::temp_directory_path() / "svogi-test-output";
#endif
    p /= sub;
    std::filesystem::create_directories(p);
    return p;
}

}  // namespace svogi::test

#pragma once
// Writes small glTF files for tests: meshes from triangle lists, materials, lights, cameras, and images.
// Tests then break them on purpose (through json()) to exercise the loader's error paths.
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace svogi::test {

struct TestMaterial {
    glm::vec4 baseColor{0.8f, 0.8f, 0.8f, 1.0f};
    std::string baseColorImage;  // uri relative to the glTF, empty: none
    bool alphaMask = false;
    float alphaCutoff = 0.5f;
    bool doubleSided = false;
    glm::vec3 emissive{0.0f};
    float emissiveStrength = 1.0f;
};

class GltfWriter {
  public:
    // A primitive of triangles (positions and UVs per corner, non-indexed data turned into an index list).
    void addTriangles(const std::vector<glm::vec3>& positions, const std::vector<glm::vec2>& uvs,
                      int material, bool withNormals = true);
    // An axis-aligned quad from the four corners (counter-clockwise seen from the front).
    void addQuad(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, const glm::vec3& d,
                 int material);
    int addMaterial(const TestMaterial& m);
    void addSun(const glm::vec3& direction, float lux);
    void addPointLight(const glm::vec3& position, float candela);
    void addSpotLight(const glm::vec3& position, const glm::vec3& direction, float candela, float innerCone,
                      float outerCone);
    void addCamera(const std::string& name, const glm::vec3& eye, const glm::vec3& target, float yfov);

    // A float accessor (no bufferView target: animation data) of `values` as SCALAR, VEC3 or VEC4.
    int addFloats(const std::vector<float>& values, const char* type);
    // An animation of one channel: `path` of node `node`, keys `times`, `values` (flattened), interpolation.
    void addChannel(int node, const char* path, const std::vector<float>& times,
                    const std::vector<float>& values, const char* interpolation);
    int nodeCount() const { return static_cast<int>(gltf_["nodes"].size()); }
    // Skins mesh node `meshNode` (its first primitive) with the joints `joints` (nodes) and their inverse
    // bind matrices: per vertex of the primitive 4 joint indices (JOINTS_0, unsigned byte) and 4 weights
    // (WEIGHTS_0, float, written as given). Returns the skin's index.
    int addSkin(int meshNode, const std::vector<int>& joints, const std::vector<glm::mat4>& inverseBind,
                const std::vector<glm::u8vec4>& vertexJoints, const std::vector<glm::vec4>& vertexWeights);

    nlohmann::json& json() { return gltf_; }
    std::vector<unsigned char>& bin() { return bin_; }
    // Writes <dir>/<name>.gltf and <name>.bin; returns the .gltf path.
    std::filesystem::path write(const std::filesystem::path& dir, const std::string& name);

    GltfWriter();

  private:
    int addAccessor(const void* data, size_t bytes, size_t count, int componentType, const char* type,
                    int target, bool minMax = false, const glm::vec3* mn = nullptr,
                    const glm::vec3* mx = nullptr);
    nlohmann::json gltf_;
    std::vector<unsigned char> bin_;
};

// A strip of two quads (rows y = 0, 1, 2) skinned to two joints: "hip" at the origin and its child "knee" at
// y = 1. Row 0 follows the hip, row 2 the knee, row 1 both (0.5 each; `unnormalized`: 1 each). The knee
// turns 90 degrees about x from 0 s to 1 s. The mesh's node sits at x = 5, which a skinned mesh ignores.
struct SkinnedStrip {
    test::GltfWriter w;
    std::vector<glm::vec3> corners;
    std::vector<glm::u8vec4> joints;
    std::vector<glm::vec4> weights;
    int knee = 0;
};

// `zeroWeights`: a corner whose weights are all zero (an error), or -1.
SkinnedStrip skinnedStrip(int zeroWeights = -1, bool unnormalized = false);

// A checkerboard RGBA PNG: `cells` x `cells` squares, odd squares transparent (alpha 0).
void writeCheckerPng(const std::filesystem::path& file, int size, int cells, glm::u8vec3 color);

std::filesystem::path testOutputDir(const std::string& sub);

}  // namespace svogi::test

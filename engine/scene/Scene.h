#pragma once
// The scene as the renderer sees it: one flattened, world-space triangle soup (so that voxelization, the
// shadow map and the G-buffer are each one draw of the whole scene), materials, decoded images, lights and
// cameras. The scene is static: node transforms are applied at load time.
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <optional>
#include <string>
#include <vector>

namespace svogi::scene {

// "file: problem" errors for anything that makes the file unusable.
class SceneError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

inline constexpr std::size_t kMaxSceneTriangles = std::size_t(1)
                                                  << 26;  // 67 M: indices fit 32 bits with room

struct Vertex {
    glm::vec3 position;  // world space
    glm::vec3 normal;    // world space, unit
    glm::vec4 tangent;   // xyz world space, w bitangent sign (B = cross(N, T) * w)
    glm::vec2 uv;
    std::uint32_t material;
};
static_assert(sizeof(Vertex) == 52);

struct Bounds {
    glm::vec3 min{1e30f};
    glm::vec3 max{-1e30f};
    void extend(const glm::vec3& p) {
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
    bool empty() const { return min.x > max.x; }
    glm::vec3 center() const { return 0.5f * (min + max); }
    glm::vec3 size() const { return max - min; }
};

enum class Wrap : std::uint32_t { Repeat = 0, Clamp = 1, Mirror = 2 };

struct TextureRef {
    int image = -1;  // index into Scene::images, -1 when the material has no such texture
    Wrap wrapS = Wrap::Repeat;
    Wrap wrapT = Wrap::Repeat;
};

enum class AlphaMode : std::uint32_t { Opaque = 0, Mask = 1, Blend = 2 };

struct Material {
    std::string name;
    glm::vec4 baseColorFactor{1.0f};
    glm::vec3 emissiveFactor{0.0f};
    float emissiveStrength = 1.0f;
    float metallic = 1.0f;
    float roughness = 1.0f;
    float normalScale = 1.0f;
    float alphaCutoff = 0.5f;
    AlphaMode alphaMode = AlphaMode::Opaque;
    bool doubleSided = false;
    TextureRef baseColor, metallicRoughness, normal, emissive;
};

struct Image {
    std::string name;  // uri or name, for messages
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;  // RGBA8
};

enum class LightType { Directional, Point, Spot };

struct Light {
    std::string name;
    LightType type = LightType::Directional;
    glm::vec3 color{1.0f};
    float intensity = 1.0f;  // lux (directional) or candela (point, spot)
    glm::vec3 position{0.0f};
    glm::vec3 direction{0.0f, 0.0f, -1.0f};  // the way the light travels
    float range = 0.0f;                      // 0: infinite
    float innerConeAngle = 0.0f;
    float outerConeAngle = 0.785398f;
};

struct Camera {
    std::string name;
    glm::vec3 position{0.0f};
    glm::quat orientation{1.0f, 0.0f, 0.0f, 0.0f};  // looks along local -Z, up +Y
    float yfov = 0.8f;
    float aspectRatio = 0.0f;  // 0: take the render target's
    float znear = 0.05f;
    float zfar = 0.0f;  // 0: infinite
    glm::vec3 forward() const { return orientation * glm::vec3(0, 0, -1); }
    glm::vec3 up() const { return orientation * glm::vec3(0, 1, 0); }
};

// What it takes to pose the scene again at any time (glTF node animation): the nodes' own transforms, the
// channels that animate them, and the vertices, lights and cameras under animated nodes as loaded. Empty for
// a scene without animations. Filled by the loader; used by poseScene.
struct AnimationRig {
    enum class Path { Translation, Rotation, Scale, Weights };
    enum class Interpolation { Step, Linear, CubicSpline };
    struct Node {
        int parent = -1;
        bool animated = false;   // this node or an ancestor is the target of a channel
        glm::mat4 matrix{1.0f};  // a node given by a matrix (never animated)
        bool hasMatrix = false;
        glm::vec3 translation{0.0f};
        glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
        glm::vec3 scale{1.0f};
        std::vector<float> weights;  // morph-target weights (node.weights, else its mesh's)
    };
    struct Channel {
        std::size_t node = 0;
        Path path = Path::Translation;
        Interpolation interpolation = Interpolation::Linear;
        std::vector<float> times;
        // Per key (CUBICSPLINE: in-tangent, value, out-tangent); rotations xyzw.
        std::vector<glm::vec4> values;
        std::size_t width = 0;  // Weights: values per key (one per morph target), in `scalars`
        std::vector<float> scalars;
    };
    // A glTF skin: its joints (nodes) and their inverse bind matrices (identity where the file gives none).
    struct Skin {
        std::vector<std::size_t> joints;
        std::vector<glm::mat4> inverseBind;
    };
    // Something under an animated node: vertices first .. first + count of Scene::vertices (a mesh), or
    // Scene::lights / Scene::cameras[first]. A skinned mesh moves with its joints instead of its node.
    struct Attached {
        std::size_t node = 0;
        std::size_t first = 0, count = 1;
        std::size_t morphFirst = 0, morphTargets = 0;  // meshes: target j's deltas at morphFirst + j * count
        int skin = -1;                                 // meshes: index into `skins`, or -1
        std::size_t skinFirst = 0;                     // its vertices' joints and weights at skinFirst + k
        // Meshes: whether the node's transform mirrors at load (the loader wound the triangles for it) and in
        // the pose poseScene last made; when the two differ the triangles' winding must be flipped to draw.
        bool mirroredAtLoad = false, mirroredNow = false;
    };
    std::vector<Node> nodes;
    std::vector<std::size_t> order;  // every node reachable from the scene's roots, parents first
    std::vector<Channel> channels;
    std::vector<Attached> meshes, lights, cameras;
    std::vector<Vertex> localVertices;  // the animated meshes' vertices in their nodes' space, in order
    std::vector<glm::vec3> morphPositions, morphNormals;  // morph-target deltas (Attached::morphFirst)
    std::vector<Skin> skins;
    std::vector<glm::uvec4> skinJoints;  // per skinned vertex: 4 indices into its skin's joints
    std::vector<glm::vec4> skinWeights;  // and their weights (normalized at load)

    bool empty() const { return channels.empty(); }
};

// One channel's value at time t (glTF 2.0 3.11): keys clamp at both ends; STEP holds the last key; LINEAR
// interpolates (rotations by spherical interpolation along the shorter arc); CUBICSPLINE is the Hermite
// spline whose tangents are scaled by the key interval. Rotations are normalized.
glm::vec4 sampleChannel(const AnimationRig::Channel& channel, double t);
// A weights channel's values at time t (one per morph target), interpolated as sampleChannel does.
std::vector<float> sampleWeights(const AnimationRig::Channel& channel, double t);
// Every node's world transform at time t (nodes that `order` does not reach: identity).
std::vector<glm::mat4> nodeWorlds(const AnimationRig& rig, double t);
// The skinning matrix of one vertex (glTF 2.0 3.7.3): the sum over its 4 influences of weight x the joint's
// world transform x its inverse bind matrix. `jointMatrices` holds world x inverse bind per joint of the
// skin.
glm::mat4 skinMatrix(const std::vector<glm::mat4>& jointMatrices, const glm::uvec4& joints,
                     const glm::vec4& weights);
// world x inverse bind for every joint of `skin`, from the nodes' world transforms.
std::vector<glm::mat4> jointMatrices(const AnimationRig::Skin& skin, const std::vector<glm::mat4>& world);
// Every node's morph weights at time t: its weights channel's, else its own (or its mesh's) defaults.
std::vector<std::vector<float>> nodeWeights(const AnimationRig& rig, double t);

struct Scene {
    std::filesystem::path path;
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;  // triangles
    std::vector<Material> materials;     // never empty: a default material is added when needed
    std::vector<Image> images;
    std::vector<Light> lights;
    std::vector<Camera> cameras;
    std::vector<std::string> warnings;
    Bounds bounds;
    std::size_t primitiveCount = 0;
    std::size_t animationCount = 0;  // glTF animations (checked at load; posed when LoadOptions::time is set)
    double animationDuration = 0.0;  // seconds: the longest animation's last key
    struct Animation {
        std::string name;  // the glTF name, else "animations[i]"
        double duration = 0.0;
    };
    std::vector<Animation> animations;  // every file's, in order
    AnimationRig rig;                   // what poseScene needs
    // With animations, `bounds` holds everything the animation reaches (sampled over its duration), so that
    // the octree's cube stays put while things move.

    std::size_t triangleCount() const { return indices.size() / 3; }
    const Light* sun() const;  // the first directional light, or null
    const Camera* findCamera(const std::string& name) const;
};

struct LoadOptions {
    // Pose every node that an animation targets (translation, rotation, scale) as its channels have it at
    // this time, in seconds, before the scene is flattened; times outside an animation's keys clamp to its
    // first or last. Unset: the nodes' own transforms (animations are still checked).
    std::optional<double> time;
};

// Loads .gltf or .glb. Throws SceneError("<file>: <problem>") when the file cannot be used; recoverable
// problems (a missing texture, an unsupported primitive mode) become warnings in Scene::warnings.
Scene loadScene(const std::filesystem::path& file, const LoadOptions& options = {});
// The same from bytes in memory (GLB when they start with its magic, else glTF JSON); `name` is what errors
// call the file, `baseDir` where its external URIs are looked for. The fuzzer's entry point.
Scene loadSceneFromMemory(const std::string& name, const unsigned char* bytes, std::size_t size,
                          const std::filesystem::path& baseDir, const LoadOptions& options = {});

// Adds another scene (another file) into `into`, placed by `place` (a world transform applied to all of it):
// its triangles, materials, images, lights, cameras and animations join `into`'s, and its animations play on
// the same clock; a camera whose name `into` has is renamed STEM:NAME (STEM: the added file's stem), with a
// warning. Throws SceneError when the two together pass the loader's triangle limit.
void appendScene(Scene& into, Scene other, const glm::mat4& place);

// Poses every animated node at `time` (seconds; all animations together, clamped to their keys) and rewrites
// the vertices, lights and cameras under them from the rig. Nothing to do for a scene without animations.
// `meshes` false: lights and cameras only (the renderer poses the vertices on the GPU, res::ScenePose).
void poseScene(Scene& scene, double time, bool meshes = true);
// Extends the scene's bounds over every pose of its animation (sampled at each key time and 64 even steps;
// the loader calls it, so that the octree's cube holds what moves).
void extendBoundsOverAnimation(Scene& scene);

// A sun for scenes that have no light, so that every scene renders lit (Sponza has none).
Light defaultSun(const Bounds& bounds);
// True when nothing in the scene emits light: no punctual light and no emissive material.
bool needsDefaultSun(const Scene& scene);

// A camera for scenes that bring none: inside the bounds, looking along the longest horizontal axis.
Camera defaultCamera(const Bounds& bounds);

}  // namespace svogi::scene

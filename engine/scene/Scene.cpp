#include "scene/Scene.h"

#include <glm/gtc/matrix_transform.hpp>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

namespace svogi::scene {

const Light* Scene::sun() const {
    for (const auto& l : lights)
        if (l.type == LightType::Directional) return &l;
    return nullptr;
}

const Camera* Scene::findCamera(const std::string& name) const {
    for (const auto& c : cameras)
        if (c.name == name) return &c;
    return nullptr;
}

Light defaultSun(const Bounds&) {
    Light sun;
    sun.name = "default sun";
    sun.type = LightType::Directional;
    // Steep and slightly across the long axis, so that Sponza's atrium gets a sunlit floor patch and
    // sunlit walls that bounce light into the arcades.
    const float azimuth = glm::radians(57.0f), elevation = glm::radians(70.0f);
    sun.direction = glm::vec3(std::cos(elevation) * std::sin(azimuth), -std::sin(elevation),
                              std::cos(elevation) * std::cos(azimuth));
    sun.color = glm::vec3(1.0f, 0.96f, 0.9f);
    sun.intensity = 14.0f;
    return sun;
}

bool needsDefaultSun(const Scene& scene) {
    if (!scene.lights.empty()) return false;
    return std::none_of(scene.materials.begin(), scene.materials.end(), [](const Material& m) {
        return m.emissiveStrength * std::max({m.emissiveFactor.x, m.emissiveFactor.y, m.emissiveFactor.z}) >
               0.0f;
    });
}

Camera defaultCamera(const Bounds& b) {
    Camera c;
    c.name = "default";
    const glm::vec3 size = b.size(), center = b.center();
    const bool alongX = size.x >= size.z;
    glm::vec3 eye = center, target = center;
    if (alongX) {
        eye.x = center.x + 0.3f * size.x;
        target.x = center.x - 0.2f * size.x;
    } else {
        eye.z = center.z + 0.3f * size.z;
        target.z = center.z - 0.2f * size.z;
    }
    eye.y = b.min.y + 0.225f * size.y;
    target.y = b.min.y + 0.34f * size.y;
    c.position = eye;
    const glm::mat4 view = glm::lookAt(eye, target, glm::vec3(0, 1, 0));
    c.orientation = glm::quat_cast(glm::mat3(glm::inverse(view)));
    c.yfov = glm::radians(60.0f);
    c.znear = std::max(0.01f, 0.001f * glm::length(size));
    return c;
}

}  // namespace svogi::scene

namespace svogi::scene {

glm::vec4 sampleChannel(const AnimationRig::Channel& ch, double t) {
    using Interp = AnimationRig::Interpolation;
    const std::size_t n = ch.times.size();
    const bool cubic = ch.interpolation == Interp::CubicSpline;
    const bool rotation = ch.path == AnimationRig::Path::Rotation;
    const auto value = [&](std::size_t k) { return ch.values[cubic ? 3 * k + 1 : k]; };
    const auto finish = [&](glm::vec4 v) {
        if (!rotation) return v;
        const float len = glm::length(v);
        return len > 0.0f ? v / len : glm::vec4(0, 0, 0, 1);
    };
    if (n == 1 || t <= ch.times.front()) return finish(value(0));
    if (t >= ch.times.back()) return finish(value(n - 1));
    const std::size_t hi = static_cast<std::size_t>(
        std::upper_bound(ch.times.begin(), ch.times.end(), static_cast<float>(t)) - ch.times.begin());
    const std::size_t lo = hi - 1;  // times[lo] <= t < times[hi]
    const double t0 = ch.times[lo], t1 = ch.times[hi];
    const float dt = static_cast<float>(t1 - t0), s = static_cast<float>((t - t0) / (t1 - t0));
    if (ch.interpolation == Interp::Step) return finish(value(lo));
    if (ch.interpolation == Interp::Linear) {
        const glm::vec4 a = value(lo), b = value(hi);
        if (!rotation) return glm::mix(a, b, s);
        const glm::quat qa(a.w, a.x, a.y, a.z);
        glm::quat qb(b.w, b.x, b.y, b.z);
        if (glm::dot(qa, qb) < 0.0f) qb = -qb;  // the shorter arc
        const glm::quat q = glm::slerp(qa, qb, s);
        return finish(glm::vec4(q.x, q.y, q.z, q.w));
    }
    const float s2 = s * s, s3 = s2 * s;
    const glm::vec4 v0 = value(lo), b0 = ch.values[3 * lo + 2], v1 = value(hi), a1 = ch.values[3 * hi];
    return finish((2 * s3 - 3 * s2 + 1) * v0 + (s3 - 2 * s2 + s) * dt * b0 + (-2 * s3 + 3 * s2) * v1 +
                  (s3 - s2) * dt * a1);
}

std::vector<float> sampleWeights(const AnimationRig::Channel& ch, double t) {
    using Interp = AnimationRig::Interpolation;
    const std::size_t n = ch.times.size(), w = ch.width;
    const bool cubic = ch.interpolation == Interp::CubicSpline;
    const auto value = [&](std::size_t k, std::size_t j) {
        return ch.scalars[(cubic ? 3 * k + 1 : k) * w + j];
    };
    std::vector<float> out(w);
    if (n == 1 || t <= ch.times.front() || t >= ch.times.back()) {
        const std::size_t k = n == 1 || t <= ch.times.front() ? 0 : n - 1;
        for (std::size_t j = 0; j < w; ++j) out[j] = value(k, j);
        return out;
    }
    const std::size_t hi = static_cast<std::size_t>(
        std::upper_bound(ch.times.begin(), ch.times.end(), static_cast<float>(t)) - ch.times.begin());
    const std::size_t lo = hi - 1;
    const float dt = ch.times[hi] - ch.times[lo], s = static_cast<float>((t - ch.times[lo]) / dt);
    const float s2 = s * s, s3 = s2 * s;
    for (std::size_t j = 0; j < w; ++j) {
        if (ch.interpolation == Interp::Step)
            out[j] = value(lo, j);
        else if (ch.interpolation == Interp::Linear)
            out[j] = value(lo, j) + (value(hi, j) - value(lo, j)) * s;
        else
            out[j] = (2 * s3 - 3 * s2 + 1) * value(lo, j) +
                     (s3 - 2 * s2 + s) * dt * ch.scalars[(3 * lo + 2) * w + j] +
                     (-2 * s3 + 3 * s2) * value(hi, j) + (s3 - s2) * dt * ch.scalars[3 * hi * w + j];
    }
    return out;
}

std::vector<glm::mat4> nodeWorlds(const AnimationRig& rig, double t) {
    const std::size_t n = rig.nodes.size();
    std::vector<glm::vec3> translation(n), scale(n);
    std::vector<glm::quat> rotation(n);
    for (std::size_t i = 0; i < n; ++i) {
        translation[i] = rig.nodes[i].translation;
        rotation[i] = rig.nodes[i].rotation;
        scale[i] = rig.nodes[i].scale;
    }
    for (const auto& ch : rig.channels) {
        if (ch.path == AnimationRig::Path::Weights) continue;  // poseScene
        const glm::vec4 v = sampleChannel(ch, t);
        switch (ch.path) {
            case AnimationRig::Path::Translation:
                translation[ch.node] = glm::vec3(v);
                break;
            case AnimationRig::Path::Rotation:
                rotation[ch.node] = glm::quat(v.w, v.x, v.y, v.z);
                break;
            case AnimationRig::Path::Scale:
                scale[ch.node] = glm::vec3(v);
                break;
            case AnimationRig::Path::Weights:
                break;
        }
    }
    std::vector<glm::mat4> world(n, glm::mat4(1.0f));
    for (std::size_t i : rig.order) {
        const auto& node = rig.nodes[i];
        const glm::mat4 local = node.hasMatrix
                                    ? node.matrix
                                    : glm::translate(glm::mat4(1.0f), translation[i]) *
                                          glm::mat4_cast(rotation[i]) * glm::scale(glm::mat4(1.0f), scale[i]);
        world[i] = node.parent >= 0 ? world[static_cast<std::size_t>(node.parent)] * local : local;
    }
    return world;
}

glm::mat4 skinMatrix(const std::vector<glm::mat4>& jointMatrices, const glm::uvec4& joints,
                     const glm::vec4& weights) {
    glm::mat4 m(0.0f);
    for (int k = 0; k < 4; ++k)
        if (weights[k] != 0.0f) m += weights[k] * jointMatrices[joints[k]];
    return m;
}

std::vector<glm::mat4> jointMatrices(const AnimationRig::Skin& skin, const std::vector<glm::mat4>& world) {
    std::vector<glm::mat4> out(skin.joints.size());
    for (std::size_t j = 0; j < skin.joints.size(); ++j) out[j] = world[skin.joints[j]] * skin.inverseBind[j];
    return out;
}

namespace {
// Normals transform by the cofactor matrix (the inverse transpose times the determinant): defined for every
// matrix, singular ones included.
glm::mat3 cofactor(const glm::mat3& m) {
    return glm::mat3(glm::cross(m[1], m[2]), glm::cross(m[2], m[0]), glm::cross(m[0], m[1]));
}
}  // namespace

std::vector<std::vector<float>> nodeWeights(const AnimationRig& rig, double t) {
    std::vector<std::vector<float>> weights(rig.nodes.size());
    for (std::size_t i = 0; i < rig.nodes.size(); ++i) weights[i] = rig.nodes[i].weights;
    for (const auto& ch : rig.channels)
        if (ch.path == AnimationRig::Path::Weights) weights[ch.node] = sampleWeights(ch, t);
    return weights;
}

namespace {

// world x inverse bind of every skin's joints.
std::vector<std::vector<glm::mat4>> skinJointMatrices(const AnimationRig& rig,
                                                      const std::vector<glm::mat4>& world) {
    std::vector<std::vector<glm::mat4>> out;
    for (const auto& s : rig.skins) out.push_back(jointMatrices(s, world));
    return out;
}

// What takes vertex k of an animated mesh to the world: its skinning matrix, else its node's transform.
glm::mat4 vertexMatrix(const AnimationRig& rig, const AnimationRig::Attached& m, std::size_t k,
                       const std::vector<glm::mat4>& world,
                       const std::vector<std::vector<glm::mat4>>& joints) {
    if (m.skin < 0) return world[m.node];
    return skinMatrix(joints[static_cast<std::size_t>(m.skin)], rig.skinJoints[m.skinFirst + k],
                      rig.skinWeights[m.skinFirst + k]);
}

// Vertex k of an animated mesh (its first local vertex at `local`) in its node's space, morphed by `w`.
Vertex morphed(const AnimationRig& rig, const AnimationRig::Attached& m, std::size_t local, std::size_t k,
               const std::vector<float>& w) {
    Vertex v = rig.localVertices[local + k];
    for (std::size_t j = 0; j < m.morphTargets && j < w.size(); ++j) {
        v.position += w[j] * rig.morphPositions[m.morphFirst + j * m.count + k];
        v.normal += w[j] * rig.morphNormals[m.morphFirst + j * m.count + k];
    }
    return v;
}
}  // namespace

void extendBoundsOverAnimation(Scene& scene) {
    const AnimationRig& rig = scene.rig;
    if (rig.empty()) return;
    std::vector<double> times;
    for (const auto& c : rig.channels) times.insert(times.end(), c.times.begin(), c.times.end());
    for (int k = 0; k <= 64; ++k) times.push_back(scene.animationDuration * k / 64.0);
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end()), times.end());  // channels often share their keys
    for (double t : times) {
        const std::vector<glm::mat4> world = nodeWorlds(rig, t);
        const std::vector<std::vector<float>> weights = nodeWeights(rig, t);
        const std::vector<std::vector<glm::mat4>> joints = skinJointMatrices(rig, world);
        std::size_t local = 0;
        for (const auto& m : rig.meshes) {
            for (std::size_t k = 0; k < m.count; ++k)
                scene.bounds.extend(
                    glm::vec3(vertexMatrix(rig, m, k, world, joints) *
                              glm::vec4(morphed(rig, m, local, k, weights[m.node]).position, 1.0f)));
            local += m.count;
        }
    }
}

void poseScene(Scene& scene, double time, bool meshes) {
    const AnimationRig& rig = scene.rig;
    if (rig.empty()) return;
    const std::vector<glm::mat4> world = nodeWorlds(rig, time);
    const std::vector<std::vector<float>> weights =
        meshes ? nodeWeights(rig, time) : std::vector<std::vector<float>>{};
    const std::vector<std::vector<glm::mat4>> joints =
        meshes ? skinJointMatrices(rig, world) : std::vector<std::vector<glm::mat4>>{};
    // Which meshes the pose mirrors (both paths: the GPU pose keeps the indices in step too). A skinned
    // mesh's transform is per vertex: it keeps the load's winding.
    for (auto& m : scene.rig.meshes)
        m.mirroredNow = m.skin < 0 ? glm::determinant(glm::mat3(world[m.node])) < 0.0f : m.mirroredAtLoad;
    std::size_t local = 0;
    for (const auto& m : rig.meshes) {
        if (!meshes) break;
        for (std::size_t k = 0; k < m.count; ++k) {
            const glm::mat4 w = vertexMatrix(rig, m, k, world, joints);  // a skinned vertex: its own
            const glm::mat3 linear(w);
            const float det = glm::determinant(linear);
            const glm::mat3 normals = cofactor(linear) * (det < 0.0f ? -1.0f : 1.0f);
            const Vertex src = morphed(rig, m, local, k, weights[m.node]);  // morph targets first
            Vertex& v = scene.vertices[m.first + k];
            v.position = glm::vec3(w * glm::vec4(src.position, 1.0f));
            const glm::vec3 n = normals * src.normal;
            v.normal = glm::length(n) > 0.0f ? glm::normalize(n) : src.normal;
            const glm::vec3 t = linear * glm::vec3(src.tangent);
            v.tangent = glm::vec4(glm::length(t) > 0.0f ? glm::normalize(t) : glm::vec3(src.tangent),
                                  src.tangent.w * (det < 0.0f ? -1.0f : 1.0f));
        }
        local += m.count;
    }
    for (const auto& l : rig.lights) {
        Light& light = scene.lights[l.first];
        light.position = glm::vec3(world[l.node][3]);
        const glm::vec3 d = glm::vec3(world[l.node] * glm::vec4(0, 0, -1, 0));
        if (glm::length(d) > 0.0f) light.direction = glm::normalize(d);  // a zero scale keeps the last one
    }
    for (const auto& c : rig.cameras) {
        Camera& camera = scene.cameras[c.first];
        camera.position = glm::vec3(world[c.node][3]);
        glm::mat3 rot(world[c.node]);
        bool ok = true;
        for (int i = 0; i < 3; ++i) {
            ok = ok && glm::length(rot[i]) > 0.0f;
            if (ok) rot[i] = glm::normalize(rot[i]);
        }
        if (ok) camera.orientation = glm::quat_cast(rot);
    }
}

}  // namespace svogi::scene

namespace svogi::scene {

void appendScene(Scene& into, Scene other, const glm::mat4& place) {
    if (into.indices.size() / 3 + other.indices.size() / 3 > kMaxSceneTriangles)
        throw SceneError(other.path.string() + ": with " + into.path.string() + ", more than " +
                         std::to_string(kMaxSceneTriangles) + " triangles, the limit");
    const auto vertexBase = static_cast<std::uint32_t>(into.vertices.size());
    const auto materialBase = static_cast<std::uint32_t>(into.materials.size());
    const int imageBase = static_cast<int>(into.images.size());
    const std::size_t nodeBase = into.rig.nodes.size(), lightBase = into.lights.size(),
                      cameraBase = into.cameras.size();
    // Everything static moves by `place` now; what is animated gets `place` as a new root node above it.
    const glm::mat3 linear(place);
    const glm::mat3 normals = glm::transpose(glm::inverse(linear));
    const bool mirrored = glm::determinant(linear) < 0.0f;
    for (Vertex v : other.vertices) {
        v.position = glm::vec3(place * glm::vec4(v.position, 1.0f));
        v.normal = glm::normalize(normals * v.normal);
        v.tangent =
            glm::vec4(glm::normalize(linear * glm::vec3(v.tangent)), v.tangent.w * (mirrored ? -1.0f : 1.0f));
        v.material += materialBase;
        into.vertices.push_back(v);
        into.bounds.extend(into.vertices.back().position);
    }
    for (std::size_t i = 0; i < other.indices.size(); i += 3) {  // a mirroring placement flips the winding
        into.indices.push_back(vertexBase + other.indices[i]);
        into.indices.push_back(vertexBase + other.indices[i + (mirrored ? 2 : 1)]);
        into.indices.push_back(vertexBase + other.indices[i + (mirrored ? 1 : 2)]);
    }
    for (Material m : other.materials) {
        for (TextureRef* t : {&m.baseColor, &m.metallicRoughness, &m.normal, &m.emissive})
            if (t->image >= 0) t->image += imageBase;
        into.materials.push_back(std::move(m));
    }
    for (auto& img : other.images) into.images.push_back(std::move(img));
    for (Light l : other.lights) {
        l.position = glm::vec3(place * glm::vec4(l.position, 1.0f));
        l.direction = glm::normalize(linear * l.direction);
        into.lights.push_back(std::move(l));
    }
    for (Camera c : other.cameras) {
        // Every camera stays usable by name (--camera): one whose name is taken is called STEM:NAME, STEM the
        // added file's name without its extension.
        if (into.findCamera(c.name)) {
            const std::string qualified = other.path.stem().string() + ":" + c.name;
            const std::string w = other.path.string() + ": camera '" + c.name + "' is called '" + qualified +
                                  "' here (the scene has one of that name)";
            spdlog::warn("{}", w);  // as the loader's warnings are
            into.warnings.push_back(w);
            c.name = qualified;
        }
        c.position = glm::vec3(place * glm::vec4(c.position, 1.0f));
        glm::mat3 rot = linear * glm::mat3_cast(c.orientation);
        for (int i = 0; i < 3; ++i) rot[i] = glm::normalize(rot[i]);
        c.orientation = glm::quat_cast(rot);
        into.cameras.push_back(std::move(c));
    }
    // Bounds: the other scene's (which hold its every pose), placed.
    if (!other.rig.empty())
        for (int k = 0; k < 8; ++k) {
            const glm::vec3 corner((k & 1) ? other.bounds.max.x : other.bounds.min.x,
                                   (k & 2) ? other.bounds.max.y : other.bounds.min.y,
                                   (k & 4) ? other.bounds.max.z : other.bounds.min.z);
            into.bounds.extend(glm::vec3(place * glm::vec4(corner, 1.0f)));
        }
    const AnimationRig& src = other.rig;
    if (!src.empty()) {
        AnimationRig& rig = into.rig;
        const std::size_t placeNode = nodeBase + src.nodes.size();
        for (AnimationRig::Node n : src.nodes) {
            n.parent = n.parent >= 0 ? n.parent + static_cast<int>(nodeBase) : static_cast<int>(placeNode);
            rig.nodes.push_back(n);
        }
        AnimationRig::Node root;
        root.hasMatrix = true;
        root.matrix = place;
        rig.nodes.push_back(root);
        rig.order.push_back(placeNode);
        for (std::size_t i : src.order) rig.order.push_back(nodeBase + i);
        for (AnimationRig::Channel c : src.channels) {
            c.node += nodeBase;
            rig.channels.push_back(std::move(c));
        }
        const std::size_t morphBase = rig.morphPositions.size(), skinBase = rig.skins.size(),
                          skinVertexBase = rig.skinJoints.size();
        for (auto m : src.meshes) {
            m.mirroredAtLoad = m.mirroredNow =
                m.mirroredAtLoad != mirrored;  // its triangles were wound for both
            m.node += nodeBase;
            m.first += vertexBase;
            m.morphFirst += morphBase;
            if (m.skin >= 0) m.skin += static_cast<int>(skinBase);
            m.skinFirst += skinVertexBase;
            rig.meshes.push_back(m);
        }
        rig.morphPositions.insert(rig.morphPositions.end(), src.morphPositions.begin(),
                                  src.morphPositions.end());
        rig.morphNormals.insert(rig.morphNormals.end(), src.morphNormals.begin(), src.morphNormals.end());
        for (AnimationRig::Skin skin : src.skins) {
            for (std::size_t& j : skin.joints) j += nodeBase;
            rig.skins.push_back(std::move(skin));
        }
        rig.skinJoints.insert(rig.skinJoints.end(), src.skinJoints.begin(), src.skinJoints.end());
        rig.skinWeights.insert(rig.skinWeights.end(), src.skinWeights.begin(), src.skinWeights.end());
        for (auto l : src.lights) rig.lights.push_back({l.node + nodeBase, l.first + lightBase, 1});
        for (auto c : src.cameras) rig.cameras.push_back({c.node + nodeBase, c.first + cameraBase, 1});
        rig.localVertices.insert(rig.localVertices.end(), src.localVertices.begin(), src.localVertices.end());
    }
    into.primitiveCount += other.primitiveCount;
    into.animationCount += other.animationCount;
    for (auto& a : other.animations) into.animations.push_back(std::move(a));
    into.animationDuration = std::max(into.animationDuration, other.animationDuration);
    for (auto& w : other.warnings) into.warnings.push_back(other.path.string() + ": " + w);
}

}  // namespace svogi::scene

#include "resources/ScenePose.h"

#include <algorithm>

namespace svogi::res {

namespace {
// An empty storage block still needs a buffer bound: one word.
gl::Buffer bufferOf(const void* data, std::size_t bytes, GLbitfield flags, const char* label) {
    static const std::uint32_t zero = 0;
    return bytes > 0 ? gl::Buffer(bytes, data, flags, label) : gl::Buffer(sizeof zero, &zero, flags, label);
}
}  // namespace

ScenePose::ScenePose(const scene::Scene& s) {
    const scene::AnimationRig& rig = s.rig;
    if (rig.empty() || rig.meshes.empty()) return;
    program_ = gl::Program({{GL_COMPUTE_SHADER, "scene/pose.comp"}});
    std::vector<gpu::PoseMesh> meshes;
    std::vector<std::uint32_t> vertexMesh;
    std::uint32_t local = 0;
    for (const auto& m : rig.meshes) {
        gpu::PoseMesh p{};
        p.first = static_cast<std::uint32_t>(m.first);
        p.localFirst = local;
        p.count = static_cast<std::uint32_t>(m.count);
        p.morphFirst = static_cast<std::uint32_t>(m.morphFirst);
        p.morphTargets = static_cast<std::uint32_t>(m.morphTargets);
        p.skinned = m.skin >= 0 ? 1u : 0u;
        p.skinFirst = static_cast<std::uint32_t>(m.skinFirst);
        p.matrix = static_cast<std::uint32_t>(matrixCount_);
        p.weightFirst = static_cast<std::uint32_t>(weightCount_);
        matrixFirst_.push_back(p.matrix);
        matrixCount_ += m.skin >= 0 ? rig.skins[static_cast<std::size_t>(m.skin)].joints.size() : 1;
        weightCount_ += m.morphTargets;
        vertexMesh.insert(vertexMesh.end(), m.count, static_cast<std::uint32_t>(meshes.size()));
        meshes.push_back(p);
        local += p.count;
    }
    vertexCount_ = local;
    std::vector<glm::vec4> morph;
    morph.reserve(2 * rig.morphPositions.size());
    for (std::size_t i = 0; i < rig.morphPositions.size(); ++i) {
        morph.emplace_back(rig.morphPositions[i], 0.0f);
        morph.emplace_back(rig.morphNormals[i], 0.0f);
    }
    std::vector<gpu::PoseSkinVertex> skin(rig.skinJoints.size());
    for (std::size_t i = 0; i < skin.size(); ++i) skin[i] = {rig.skinJoints[i], rig.skinWeights[i]};
    local_ =
        bufferOf(rig.localVertices.data(), rig.localVertices.size() * sizeof(scene::Vertex), 0, "pose.local");
    vertexMesh_ =
        bufferOf(vertexMesh.data(), vertexMesh.size() * sizeof(std::uint32_t), 0, "pose.vertexMesh");
    meshes_ = bufferOf(meshes.data(), meshes.size() * sizeof(gpu::PoseMesh), 0, "pose.meshes");
    morph_ = bufferOf(morph.data(), morph.size() * sizeof(glm::vec4), 0, "pose.morph");
    skin_ = bufferOf(skin.data(), skin.size() * sizeof(gpu::PoseSkinVertex), 0, "pose.skin");
    matrices_ = bufferOf(nullptr, matrixCount_ * sizeof(glm::mat4), GL_DYNAMIC_STORAGE_BIT, "pose.matrices");
    weights_ = bufferOf(nullptr, weightCount_ * sizeof(float), GL_DYNAMIC_STORAGE_BIT, "pose.weights");
}

void ScenePose::pose(const scene::AnimationRig& rig, double time, const gl::Buffer& vertices) {
    if (vertexCount_ == 0) return;
    // The channels on the CPU: a matrix per node or joint, a weight per morph target (nodes, not vertices).
    const std::vector<glm::mat4> world = scene::nodeWorlds(rig, time);
    const std::vector<std::vector<float>> nodeWeights =
        weightCount_ > 0 ? scene::nodeWeights(rig, time) : std::vector<std::vector<float>>{};
    std::vector<glm::mat4> matrices;
    matrices.reserve(matrixCount_);
    std::vector<float> weights;
    weights.reserve(weightCount_);
    for (const auto& m : rig.meshes) {
        if (m.skin >= 0) {
            const std::vector<glm::mat4> joints =
                scene::jointMatrices(rig.skins[static_cast<std::size_t>(m.skin)], world);
            matrices.insert(matrices.end(), joints.begin(), joints.end());
        } else {
            matrices.push_back(world[m.node]);
        }
        for (std::size_t j = 0; j < m.morphTargets; ++j)  // missing weights are zero, as in poseScene
            weights.push_back(j < nodeWeights[m.node].size() ? nodeWeights[m.node][j] : 0.0f);
    }
    if (!matrices.empty()) matrices_.upload(0, matrices.size() * sizeof(glm::mat4), matrices.data());
    if (!weights.empty()) weights_.upload(0, weights.size() * sizeof(float), weights.data());

    const std::pair<GLuint, const gl::Buffer*> bindings[] = {
        {gpu::kSsboPoseLocal, &local_},     {gpu::kSsboPoseVertexMesh, &vertexMesh_},
        {gpu::kSsboPoseMeshes, &meshes_},   {gpu::kSsboPoseMorph, &morph_},
        {gpu::kSsboPoseSkin, &skin_},       {gpu::kSsboPoseMatrices, &matrices_},
        {gpu::kSsboPoseWeights, &weights_}, {gpu::kSsboSceneVertices, &vertices}};
    for (const auto& [index, buffer] : bindings) buffer->bindBase(GL_SHADER_STORAGE_BUFFER, index);
    program_.use();
    glUniform1ui(gpu::kLocPoseVertexCount, vertexCount_);
    glDispatchCompute((vertexCount_ + 63) / 64, 1, 1);
    // The vertices are drawn (attributes, indices) and read as storage (the compute voxelizer) next.
    glMemoryBarrier(GL_VERTEX_ATTRIB_ARRAY_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);
    for (const auto& [index, buffer] : bindings) glBindBufferBase(GL_SHADER_STORAGE_BUFFER, index, 0);
}

}  // namespace svogi::res

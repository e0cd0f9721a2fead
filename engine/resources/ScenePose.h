#pragma once
// A scene's animation posed on the GPU (glTF node animation, morph targets, skins): what scene::poseScene
// does for the vertices, in shaders/scene/pose.comp, written straight into the scene's vertex buffer, which
// every pass then reads. The rig's bind-space vertices, morph deltas and skin weights go to the GPU once; a
// frame uploads only the nodes' or joints' matrices and the morph weights, which the CPU computes from the
// channels.
#include <cstdint>
#include <vector>

#include "gl/Objects.h"
#include "gl/Program.h"
#include "scene/Scene.h"
#include "shared/interop.h"

namespace svogi::res {

class ScenePose {
  public:
    explicit ScenePose(const scene::Scene& scene);  // nothing to hold for a scene without animations

    // Writes the vertices of every animated mesh at `time` into `vertices` (the scene's vertex buffer, bound
    // as storage for the pass; no binding outlives it).
    void pose(const scene::AnimationRig& rig, double time, const gl::Buffer& vertices);
    std::uint32_t vertexCount() const { return vertexCount_; }
    gl::Program& program() { return program_; }

  private:
    std::uint32_t vertexCount_ = 0;
    std::vector<std::uint32_t> matrixFirst_;  // per mesh: where its matrices start
    std::size_t matrixCount_ = 0, weightCount_ = 0;
    gl::Buffer local_, vertexMesh_, meshes_, morph_, skin_, matrices_, weights_;
    gl::Program program_;
};

}  // namespace svogi::res

#pragma once
// The scene on the GPU: one vertex and index buffer for the whole scene (triangles grouped by how they must
// be drawn), materials and punctual lights as SSBOs, and every texture as a layer of one of two texture
// arrays (sRGB: base colour and emissive; linear: normal and metallic-roughness). One binding set serves
// every pass, so voxelization can draw the whole scene at once.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "gl/Objects.h"
#include "resources/ScenePose.h"
#include "scene/Scene.h"
#include "shared/interop.h"

namespace svogi::res {

struct DrawRange {
    std::uint32_t firstIndex = 0;
    std::uint32_t indexCount = 0;
};

struct SceneGpuSettings {
    int maxTextureSize = 1024;  //!< texture array layer size in texels, 64..4096 (larger images are reduced)
    float anisotropy =
        8.0f;  //!< max anisotropic filtering, 1..16 (llvmpipe: 1, its anisotropic path costs ~200x)
    //! GPU memory for both texture arrays with their mipmaps; layers shrink (to 64 px at least) to fit it
    std::size_t textureBudgetBytes = std::size_t(512) << 20;
};

class SceneGpu {
  public:
    SceneGpu(const scene::Scene& scene, const SceneGpuSettings& settings = {});

    // Binds vertex array, materials, lights and textures (the complete input set of a scene draw).
    void bind() const;
    void draw(const DrawRange& r) const;
    // Writes the vertices and lights that the scene's animation moves (after scene::poseScene).
    void updatePose(const scene::Scene& scene);
    // Poses the animated vertices at `time` on the GPU (ScenePose) and writes the lights (after
    // scene::poseScene(scene, time, false) has posed them on the CPU).
    void poseOnGpu(const scene::Scene& scene, double time);
    const gl::Buffer& vertexBuffer() const { return vertices_; }
    // The pose pass's program, for the renderer's ProgramRegistry (F5); null for a scene that does not move.
    gl::Program* poseProgram() { return pose_.vertexCount() > 0 ? &pose_.program() : nullptr; }

    // Triangle groups: opaque single-sided (back faces culled), opaque double-sided, alpha-masked.
    DrawRange opaqueSingleSided, opaqueDoubleSided, masked;
    DrawRange all() const { return {0, indexCount_}; }

    const scene::Bounds& bounds() const { return bounds_; }
    std::size_t triangleCount() const { return indexCount_ / 3; }
    std::uint32_t punctualLightCount() const { return punctualLights_; }
    std::size_t textureBytes() const { return textureBytes_; }

  private:
    static std::vector<gpu::GpuLight> punctualLights(const scene::Scene& scene);

    void uploadLights(const scene::Scene& scene);
    // Flips the winding of the animated meshes whose pose mirrors other than their load did (or no longer
    // does), so that culling and gl_FrontFacing keep their front faces.
    void updateWinding(const scene::Scene& scene);

    gl::VertexArray vao_;
    gl::Buffer vertices_, indices_, materials_, lights_;
    gl::Texture srgbArray_, linearArray_;
    gl::Sampler materialSampler_;
    std::uint32_t indexCount_ = 0;
    std::uint32_t punctualLights_ = 0;
    std::size_t textureBytes_ = 0;
    scene::Bounds bounds_;
    ScenePose pose_;
    // An animated scene's index buffer as uploaded, and where each animated mesh's triangles are in it.
    std::vector<std::uint32_t> indexCopy_;
    std::vector<std::vector<std::uint32_t>> meshTriangles_;
    std::vector<char> meshFlipped_;
};

}  // namespace svogi::res

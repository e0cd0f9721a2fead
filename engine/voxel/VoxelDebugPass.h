#pragma once
// The octree's most important debug tool: the nodes of one level drawn as boxes coloured by albedo, normal
// or level, solid or as wireframe, over the scene (depth-tested against it) or alone; and the voxel fragment
// list as points. Draws into the lighting pass's HDR target.
#include <glm/glm.hpp>

#include "gl/Objects.h"
#include "gl/Program.h"
#include "platform/Profiler.h"
#include "settings/Field.h"
#include "shared/interop.h"
#include "resources/OctreeGpu.h"

namespace svogi::voxel {

enum class DebugColor : std::uint32_t {
    Albedo = gpu::kDebugColorAlbedo,
    Normal = gpu::kDebugColorNormal,
    Level = gpu::kDebugColorLevel,
    Radiance = gpu::kDebugColorRadiance
};

struct VoxelDebugSettings {
    int level = -1;
    DebugColor color = DebugColor::Albedo;
    bool wireframe = false;
    bool overScene = false;

    static constexpr auto fields() {
        using S = VoxelDebugSettings;
        using settings::field;
        return std::tuple{
            field<&S::level>({.key = "level",
                              .label = "level shown",
                              .help = "octree level drawn (-1 or past the tree's leaves: the leaves)",
                              .min = -1,
                              .max = gpu::kMaxLevels - 1}),
            field<&S::color>({.key = "color",
                              .label = "colour by",
                              .help = "what colours the boxes (radiance: the light injected into the leaves, "
                                      "or an interior node's mean mipmapped radiance, linear)",
                              .cli = "voxel-color",
                              .choices = "albedo|normal|level|radiance"}),
            field<&S::wireframe>({.key = "wireframe",
                                  .label = "wireframe",
                                  .help = "boxes as edges",
                                  .cli = "voxel-wireframe"}),
            field<&S::overScene>({.key = "over_scene",
                                  .label = "over the scene",
                                  .help = "draw over the lit scene instead of on black"}),
        };
    }
};

class VoxelDebugPass {
  public:
    explicit VoxelDebugPass(gl::ProgramRegistry& programs);
    ~VoxelDebugPass();
    VoxelDebugSettings settings;

    // `fragments`: draw the fragment list instead of a level. `sceneDepth`: the G-buffer depth for overScene.
    void render(const res::OctreeGpu& octree, bool fragments, const gl::Texture& target,
                const gl::Texture& sceneDepth, const glm::mat4& viewProj, platform::Profiler& profiler);
    void drawUi(int maxLevel);

  private:
    gl::ProgramRegistry& registry_;
    gl::Program program_;
    gl::Texture depth_;
    gl::Framebuffer fbo_, depthSource_;
    GLuint fboColor_ = 0, depthSourceId_ = 0;
    gl::VertexArray vao_;
};

}  // namespace svogi::voxel

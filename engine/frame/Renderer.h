#pragma once
// The frame as a chain of passes: octree rebuild -> shadow map -> G-buffer -> light injection and cone
// tracing -> lighting -> (octree debug view) -> tone map -> overlay. The only place that hands one pass's
// outputs to another's inputs. It is given a current GL context and a scene; it never creates either.
#include <glm/glm.hpp>

#include <functional>
#include <optional>

#include "gi/GiPass.h"
#include "gl/Program.h"
#include "gl/UniformBlock.h"
#include "platform/GlContext.h"
#include "platform/Profiler.h"
#include "render/GBufferPass.h"
#include "render/LightingPass.h"
#include "resources/SceneGpu.h"
#include "render/ShadowPass.h"
#include "render/ToneMapPass.h"
#include "frame/View.h"
#include "scene/Scene.h"
#include "shared/interop.h"
#include "voxel/OctreeBuilder.h"
#include "voxel/VoxelDebugPass.h"

namespace svogi::frame {

struct CameraView {
    glm::vec3 position{0.0f};
    glm::mat4 view{1.0f};
    glm::mat4 proj{1.0f};
};

// The camera matrices for a glTF camera (or the free-fly camera) at a render target's aspect.
CameraView makeCameraView(const scene::Camera& camera, int width, int height);
CameraView lookAtView(const glm::vec3& eye, const glm::vec3& target, float yfov, int width, int height,
                      float znear = 0.05f);

struct SunSettings {
    bool enabled = true;
    float azimuthDeg = 0.0f;      //!< direction the sunlight travels, around +Y, degrees 0..360
    float elevationDeg = 60.0f;   //!< height of the sun above the horizon, degrees 0..90
    glm::vec3 color{1.0f};        //!< linear colour, 0..1
    float illuminance = 3.0f;     //!< E in lux on a surface facing the sun, 0..100
    glm::vec3 direction() const;  // the way sunlight travels (unit)
    static SunSettings fromLight(const scene::Light& l);
    void drawUi();
};

struct FrameInput {
    CameraView camera;
    int width = 0, height = 0;
    View view;
};

class Renderer {
  public:
    Renderer(const platform::ContextInfo& context, const scene::Scene& scene);

    // Draws on top of the tone-mapped image (ImGui): framebuffer, width, height.
    using Overlay = std::function<void(GLuint, int, int)>;

    // Renders one frame into output() (LDR, sRGB-encoded) and hdr() (linear radiance or data).
    void render(const FrameInput& in, const Overlay& overlay = {});

    const gl::Texture& hdr() const { return lighting_.hdr(); }
    const gl::Texture& output() const { return toneMap_.output(); }
    GLuint outputFramebuffer() const { return toneMap_.framebuffer(); }

    void drawUi();  // the renderer's own sections (each pass draws its settings)

    platform::Profiler& profiler() { return profiler_; }
    gl::ProgramRegistry& programs() { return programs_; }
    const res::SceneGpu& sceneGpu() const { return sceneGpu_; }
    const scene::Scene& scene() const { return scene_; }
    SunSettings sun;
    render::ShadowPass& shadow() { return shadow_; }
    render::LightingPass& lighting() { return lighting_; }
    render::ToneMapPass& toneMap() { return toneMap_; }
    voxel::OctreeBuilder& octree() { return octree_; }
    voxel::VoxelDebugPass& voxelDebug() { return voxelDebug_; }
    gi::GiPass& gi() { return gi_; }

  private:
    const scene::Scene& scene_;
    platform::Profiler profiler_;
    gl::ProgramRegistry programs_;
    res::SceneGpu sceneGpu_;
    render::ShadowPass shadow_;
    render::GBufferPass gbuffer_;
    render::LightingPass lighting_;
    render::ToneMapPass toneMap_;
    voxel::OctreeBuilder octree_;
    voxel::VoxelDebugPass voxelDebug_;
    gi::GiPass gi_;
    gl::UniformBlock<gpu::FrameUniforms> frameBlock_;
};

}  // namespace svogi::frame

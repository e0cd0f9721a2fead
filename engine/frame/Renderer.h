#pragma once
// The frame as a chain of passes: octree rebuild -> shadow map -> G-buffer -> light injection and cone
// tracing -> lighting -> (octree debug view) -> tone map -> overlay. The only place that hands one pass's
// outputs to another's inputs. It is given a current GL context and a scene; it never creates either.
#include <glm/glm.hpp>

#include <functional>
#include <optional>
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
#include "settings/Field.h"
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

// The scene's sun (or the default one); the panel and --sun change it.
struct SunSettings {
    bool enabled = true;
    float azimuthDeg = 0.0f;
    float elevationDeg = 60.0f;
    glm::vec3 color{1.0f};
    float illuminance = 3.0f;
    glm::vec3 direction() const;  // the way sunlight travels (unit)
    static SunSettings fromLight(const scene::Light& l);

    static constexpr auto fields() {
        using S = SunSettings;
        using settings::field;
        return std::tuple{
            field<&S::enabled>({.key = "enabled", .label = "sun", .help = "the sun lights the scene"}),
            field<&S::azimuthDeg>({.key = "azimuth_deg",
                                   .label = "azimuth",
                                   .help = "direction the sunlight travels, around +Y",
                                   .unit = "deg",
                                   .min = 0,
                                   .max = 360}),
            field<&S::elevationDeg>({.key = "elevation_deg",
                                     .label = "elevation",
                                     .help = "height of the sun above the horizon",
                                     .unit = "deg",
                                     .min = 0,
                                     .max = 90}),
            field<&S::color>(
                {.key = "color", .label = "sun colour", .help = "linear colour", .min = 0, .max = 1}),
            field<&S::illuminance>({.key = "illuminance",
                                    .label = "illuminance",
                                    .help = "E on a surface facing the sun",
                                    .unit = "lux",
                                    .min = 0,
                                    .max = 100,
                                    .scale = settings::Scale::Log}),
        };
    }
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

    // The scene was posed at another time (scene::poseScene): moved vertices and lights go to the GPU, and a
    // sun on an animated node turns the sun's direction with it. The octree follows at the next rebuild.
    void sceneMoved();
    // The same with the vertices posed on the GPU at `time` (res::ScenePose, at the start of the next
    // render, timed as its `pose` stage), after scene::poseScene(scene, time, false) has posed the lights and
    // cameras.
    void sceneMovedTo(double time);

    platform::Profiler& profiler() { return profiler_; }
    bool softwareRenderer() const { return software_; }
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
    bool software_ = false;  // llvmpipe and friends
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
    std::optional<double> poseTime_;  // a GPU pose due at the next render
    void turnSun();
};

}  // namespace svogi::frame

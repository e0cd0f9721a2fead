#include "frame/Renderer.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <imgui.h>

#include <cmath>

#include "ui/SettingsUi.h"

namespace svogi::frame {

namespace {
glm::mat4 perspective(float yfov, float aspect, float znear, float zfar) {
    return zfar > 0.0f ? glm::perspective(yfov, aspect, znear, zfar)
                       : glm::infinitePerspective(yfov, aspect, znear);
}
}  // namespace

CameraView makeCameraView(const scene::Camera& c, int width, int height) {
    CameraView v;
    v.position = c.position;
    v.view = glm::lookAt(c.position, c.position + c.forward(), c.up());
    const float aspect = static_cast<float>(width) / static_cast<float>(height);
    v.proj = perspective(c.yfov, aspect, c.znear, c.zfar);
    return v;
}

CameraView lookAtView(const glm::vec3& eye, const glm::vec3& target, float yfov, int width, int height,
                      float znear) {
    CameraView v;
    v.position = eye;
    glm::vec3 f = glm::normalize(target - eye);
    const glm::vec3 up = std::abs(f.y) > 0.999f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
    v.view = glm::lookAt(eye, target, up);
    v.proj = perspective(yfov, static_cast<float>(width) / static_cast<float>(height), znear, 0.0f);
    return v;
}

glm::vec3 SunSettings::direction() const {
    const float az = glm::radians(azimuthDeg), el = glm::radians(elevationDeg);
    return glm::normalize(glm::vec3(std::cos(el) * std::sin(az), -std::sin(el), std::cos(el) * std::cos(az)));
}

SunSettings SunSettings::fromLight(const scene::Light& l) {
    SunSettings s;
    const glm::vec3 d = glm::normalize(l.direction);
    s.elevationDeg = glm::degrees(std::asin(glm::clamp(-d.y, -1.0f, 1.0f)));
    s.azimuthDeg = glm::degrees(std::atan2(d.x, d.z));
    if (s.azimuthDeg < 0.0f) s.azimuthDeg += 360.0f;
    s.color = l.color;
    s.illuminance = l.intensity;
    return s;
}

Renderer::Renderer(const platform::ContextInfo& context, const scene::Scene& scene)
    : scene_(scene),
      software_(context.softwareRenderer),
      profiler_(context.timerQueriesTrusted),
      sceneGpu_(scene, res::SceneGpuSettings{1024, context.softwareRenderer ? 1.0f : 8.0f}),
      shadow_(programs_),
      gbuffer_(programs_),
      lighting_(programs_),
      toneMap_(programs_),
      octree_(programs_, scene, context.softwareRenderer),
      voxelDebug_(programs_),
      gi_(programs_) {
    if (gl::Program* pose = sceneGpu_.poseProgram()) programs_.add(pose);  // F5 reloads it with the others
    // A scene that nothing lights (Sponza) gets a default sun; one lit by its own lamps or emitters keeps
    // exactly its lights (cornell-emissive is lit by its panel alone).
    const scene::Light* s = scene.sun();
    sun = SunSettings::fromLight(s ? *s : scene::defaultSun(scene.bounds));
    if (!s && !scene::needsDefaultSun(scene)) sun.enabled = false;
}

void Renderer::sceneMoved() {
    sceneGpu_.updatePose(scene_);
    poseTime_.reset();
    turnSun();
}

void Renderer::sceneMovedTo(double time) {
    poseTime_ = time;
    turnSun();
}

void Renderer::turnSun() {
    const scene::Light* s = scene_.sun();
    for (const auto& l : scene_.rig.lights)
        if (s && &scene_.lights[l.first] == s) {
            const SunSettings moved = SunSettings::fromLight(*s);
            sun.azimuthDeg = moved.azimuthDeg;
            sun.elevationDeg = moved.elevationDeg;
        }
}

void Renderer::render(const FrameInput& in, const Overlay& overlay) {
    profiler_.beginFrame();
    if (poseTime_) {
        platform::Profiler::Scope scope(profiler_, "pose");
        sceneGpu_.poseOnGpu(scene_, *poseTime_);
        poseTime_.reset();
    }
    const ViewInfo& view = in.view.info();
    const bool debugView = view.overlay;  // the octree over the lit scene
    if (gi_.settings.enabled || debugView) octree_.update(sceneGpu_, profiler_);  // GI off: direct light only
    const glm::vec3 sunDir = sun.direction();
    shadow_.render(sceneGpu_, sunDir, profiler_);
    const res::ShadowMap shadowMap = shadow_.output();

    gpu::FrameUniforms f{};
    f.view = in.camera.view;
    f.proj = in.camera.proj;
    f.viewProj = in.camera.proj * in.camera.view;
    f.invViewProj = glm::inverse(f.viewProj);
    f.sunShadow = shadowMap.worldToClip;
    f.cameraPos = in.camera.position;
    f.punctualLightCount = sceneGpu_.punctualLightCount();
    f.sunDirection = sunDir;
    f.sunEnabled = sun.enabled ? 1u : 0u;
    f.sunIlluminance = sun.color * sun.illuminance;
    f.shadowTexelWorld = shadowMap.texelWorldSize;
    f.shadowPcfRadius = shadow_.settings.pcfRadius;
    f.shadowNormalOffset = shadow_.settings.normalOffset;
    f.shadowDepthBias = shadow_.settings.depthBias;
    frameBlock_.update(f);
    frameBlock_.bind(gpu::kUboFrame);

    gbuffer_.render(sceneGpu_, f.viewProj, in.width, in.height, profiler_);
    const res::GBufferTextures gbuffer = gbuffer_.textures();
    render::IndirectInput indirect;
    if (gi_.settings.enabled) {
        gi_.inject(octree_.tree(), shadowMap, profiler_);
        gi_.trace(octree_.tree(), gbuffer, f.viewProj, profiler_);
        indirect = {&gi_.diffuse(), &gi_.specular(), gi_.settings.diffuseStrength,
                    gi_.settings.specularStrength, gi_.settings.aoStrength};
    }
    lighting_.render(gbuffer, shadowMap, indirect,
                     static_cast<int>(debugView ? ViewKind::Final : in.view.kind), profiler_);
    if (debugView) {
        if (view.takesLevel && in.view.voxelLevel >= 0) voxelDebug_.settings.level = in.view.voxelLevel;
        voxelDebug_.render(octree_.tree(), in.view.kind == ViewKind::Fragments, lighting_.hdr(),
                           *gbuffer.depth, f.viewProj, profiler_);
    }
    toneMap_.render(lighting_.hdr(), static_cast<int>(view.kind), view.toneMapped, profiler_);
    if (overlay) {
        platform::Profiler::Scope scope(profiler_, "ui");
        overlay(toneMap_.framebuffer(), in.width, in.height);
    }
    profiler_.endFrame();
}

void Renderer::drawUi() {
    if (ImGui::CollapsingHeader("Sun", ImGuiTreeNodeFlags_DefaultOpen)) ui::drawSettings(sun);
    if (ImGui::CollapsingHeader("Sparse voxel octree", ImGuiTreeNodeFlags_DefaultOpen)) octree_.drawUi();
    if (ImGui::CollapsingHeader("Global illumination", ImGuiTreeNodeFlags_DefaultOpen)) gi_.drawUi();
    if (ImGui::CollapsingHeader("Octree debug view")) voxelDebug_.drawUi(octree_.settings.levels);
    if (ImGui::CollapsingHeader("Shadow map")) shadow_.drawUi();
    if (ImGui::CollapsingHeader("Lighting")) lighting_.drawUi();
    if (ImGui::CollapsingHeader("Tone mapping", ImGuiTreeNodeFlags_DefaultOpen)) toneMap_.drawUi();
}

}  // namespace svogi::frame

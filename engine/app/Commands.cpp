#include "app/Commands.h"

#include <GLFW/glfw3.h>
#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "app/FlyCamera.h"
#include "app/Panel.h"
#include "platform/DispatchTimer.h"
#include "platform/HeadlessContext.h"
#include "platform/Window.h"
#include "gl/Readback.h"
#include "cpu/RayTracer.h"
#include "frame/Renderer.h"
#include "scene/Scene.h"
#include "ui/ImGuiLayer.h"

namespace svogi::app {

void parseSize(const std::string& s, int& width, int& height) {
    int w = 0, h = 0;
    char x = 0, extra = 0;
    std::istringstream in(s);
    if (!(in >> w >> x >> h) || (x != 'x' && x != 'X') || (in >> extra) || w < 1 || h < 1 ||
        w > kMaxOutputSide || h > kMaxOutputSide)
        throw std::invalid_argument("--size '" + s + "' is not WxH with 1.." +
                                    std::to_string(kMaxOutputSide) + " pixels per side");
    width = w;
    height = h;
}

glm::vec3 parseVec3(const std::string& s, const char* what) {
    glm::vec3 v;
    char c1 = 0, c2 = 0, extra = 0;
    std::istringstream in(s);
    if (!(in >> v.x >> c1 >> v.y >> c2 >> v.z) || c1 != ',' || c2 != ',' || (in >> extra) ||
        !std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
        throw std::invalid_argument(std::string(what) + " '" + s + "' is not X,Y,Z");
    return v;
}

namespace {

scene::Scene loadReported(const std::string& file, const std::optional<double>& time) {
    const auto t0 = std::chrono::steady_clock::now();
    scene::Scene s;
    try {
        s = scene::loadScene(file, {time});
    } catch (const std::bad_alloc&) {  // a size the file asks for that memory cannot hold: name the file
        throw std::runtime_error(file + ": out of memory while loading");
    } catch (const std::length_error&) {
        throw std::runtime_error(file + ": a size in the file is too large to load");
    }
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    spdlog::info("{}: {} triangles, {} materials, {} images, {} lights, {} cameras ({:.0f} ms)", file,
                 s.triangleCount(), s.materials.size(), s.images.size(), s.lights.size(), s.cameras.size(),
                 ms);
    if (scene::needsDefaultSun(s)) spdlog::info("{}: nothing lights the scene, a default sun is used", file);
    if (s.animationCount > 0)
        spdlog::info("{}: {} animation(s), {:.2f} s; {}", file, s.animationCount, s.animationDuration,
                     time ? "posed at " + std::to_string(*time) + " s" : "not played (--time poses them)");
    return s;
}

// "FILE@X,Y,Z[,SCALE]" -> the file and its placement (translation, uniform scale); "FILE" alone: identity.
std::pair<std::string, glm::mat4> parsePlacement(const std::string& arg) {
    const std::size_t at = arg.rfind('@');
    // A placement has commas; "sprite@2x.gltf" is a file name.
    if (at == std::string::npos || arg.find(',', at) == std::string::npos) return {arg, glm::mat4(1.0f)};
    const std::string file = arg.substr(0, at), where = arg.substr(at + 1);
    float scale = 1.0f;
    std::string xyz = where;
    if (std::count(where.begin(), where.end(), ',') == 3) {
        const std::size_t last = where.rfind(',');
        xyz = where.substr(0, last);
        std::istringstream in(where.substr(last + 1));
        char extra = 0;
        if (!(in >> scale) || (in >> extra) || !std::isfinite(scale) || !(scale > 0.0f))
            throw std::invalid_argument("--add '" + arg + "': the scale is not a finite number > 0");
    }
    const glm::vec3 t = parseVec3(xyz, "--add placement");
    return {file, glm::scale(glm::translate(glm::mat4(1.0f), t), glm::vec3(scale))};
}

// The scene argument and every --add file, merged into one scene on one clock.
scene::Scene loadAll(const CommonOptions& o) {
    std::vector<std::pair<std::string, glm::mat4>> added;  // every placement checked before any loading
    for (const std::string& arg : o.add) added.push_back(parsePlacement(arg));
    scene::Scene s = loadReported(o.scene, o.time);
    // A scene that nothing lights gets the default sun; a lamp or a glowing object added to it should not
    // put that sun out, so it becomes one of the scene's lights before the others join.
    if (!o.add.empty() && scene::needsDefaultSun(s)) s.lights.push_back(scene::defaultSun(s.bounds));
    for (const auto& [file, place] : added) scene::appendScene(s, loadReported(file, o.time), place);
    if (!o.add.empty())
        spdlog::info("{} file(s) in one scene: {} triangles, {} lights, {} cameras, {} animation(s)",
                     1 + o.add.size(), s.triangleCount(), s.lights.size(), s.cameras.size(),
                     s.animationCount);
    return s;
}

// The glTF camera asked for, the scene's first, or a default one for scenes without cameras.
scene::Camera pickCamera(const CommonOptions& o, const scene::Scene& s) {
    scene::Camera cam;
    if (!o.camera.empty()) {
        const scene::Camera* c = s.findCamera(o.camera);
        if (!c) {
            std::string names;
            for (const auto& sc : s.cameras) names += (names.empty() ? "" : ", ") + sc.name;
            throw std::invalid_argument(o.scene + ": no camera named '" + o.camera +
                                        "' (cameras: " + (names.empty() ? "none" : names) + ")");
        }
        cam = *c;
    } else if (!s.cameras.empty()) {
        cam = s.cameras.front();
    } else {
        cam = scene::defaultCamera(s.bounds);
    }
    if (o.eye) {
        cam.position = *o.eye;
        const glm::mat4 view =
            glm::lookAt(*o.eye, *o.target,
                        std::abs(glm::normalize(*o.target - *o.eye).y) > 0.999f ? glm::vec3(0, 0, 1)
                                                                                : glm::vec3(0, 1, 0));
        cam.orientation = glm::quat_cast(glm::mat3(glm::inverse(view)));
        cam.zfar = 0.0f;
    }
    if (o.fovDeg > 0.0f) cam.yfov = glm::radians(o.fovDeg);
    return cam;
}

// A settings struct as JSON, from its table: numbers, on/off as booleans, choices by name, colours as
// [r,g,b].
template <class T>
nlohmann::json settingsJson(const T& s) {
    nlohmann::json j = nlohmann::json::object();
    settings::forEachField<T>([&](const auto& f) {
        switch (f.kind) {
            case settings::Kind::Bool:
                j[f.meta.key] = f.get(s) != 0.0;
                break;
            case settings::Kind::Choice:
                j[f.meta.key] = settings::choiceNames(f.meta)[static_cast<std::size_t>(f.get(s))];
                break;
            case settings::Kind::Color: {
                const glm::vec3 c = *f.color(const_cast<T&>(s));
                j[f.meta.key] = {c.x, c.y, c.z};
                break;
            }
            default:
                j[f.meta.key] = f.get(s);
        }
    });
    return j;
}

void writeOutput(const std::string& out, frame::Renderer& r) {
    const std::filesystem::path p(out);
    const std::string ext = p.extension().string();
    if (ext == ".png") {
        cpu::writePng(p, gl::readRgba8(r.output()));
    } else if (ext == ".hdr") {
        cpu::writeHdr(p, gl::readRgbaFloat(r.hdr()));
    } else {
        throw std::invalid_argument(out + ": output must end in .png or .hdr");
    }
}

// The scene clock of render --frames and bench --animate: 1/30 s per frame from --time.
constexpr double kFrameStep = 1.0 / 30.0;

// Poses the scene at `time` and hands what moved to the renderer; returns the milliseconds it took.
// Poses the scene at `time`: on the GPU (--pose gpu; auto on hardware) the CPU poses only lights and cameras
// and the renderer's next frame the vertices (its `pose` stage); on the CPU (auto on a software renderer,
// docs/performance.md) everything, then uploaded. Returns the milliseconds spent here (the bench's
// `animate`).
double advanceScene(scene::Scene& s, frame::Renderer& renderer, double time, frame::PoseOn on) {
    const auto t0 = std::chrono::steady_clock::now();
    const bool gpu = on == frame::PoseOn::Gpu || (on == frame::PoseOn::Auto && !renderer.softwareRenderer());
    scene::poseScene(s, time, !gpu);
    if (gpu)
        renderer.sceneMovedTo(time);
    else
        renderer.sceneMoved();
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void checkGlErrors(platform::DebugOutput& debug) {
    if (debug.errorCount() > 0)
        throw std::runtime_error("OpenGL reported " + std::to_string(debug.errorCount()) +
                                 " error(s); last: " + debug.lastError());
}

// "X,Y" inside a width x height image, or a one-line error naming the option.
glm::ivec2 parseProbePixel(const std::string& text, int width, int height) {
    glm::ivec2 p{0};
    char comma = 0;
    std::istringstream in(text);
    if (!(in >> p.x >> comma >> p.y) || comma != ',' || !(in >> std::ws).eof())
        throw std::invalid_argument("--probe '" + text + "' is not X,Y (a pixel, from the image's top left)");
    if (p.x < 0 || p.y < 0 || p.x >= width || p.y >= height)
        throw std::invalid_argument("--probe " + text + " lies outside the " + std::to_string(width) + "x" +
                                    std::to_string(height) + " image");
    return p;
}

// The probed pixel's cones as a table on stdout (docs/architecture.md, "Looking at one pixel's cones").
void printProbe(const std::optional<gi::ConeProbe>& probe, glm::ivec2 imagePixel) {
    if (!probe) {
        std::printf("pixel %d,%d: no surface, nothing traced\n", imagePixel.x, imagePixel.y);
        return;
    }
    const gi::ConeProbe& p = *probe;
    std::printf(
        "pixel %d,%d: indirect diffuse %.5g %.5g %.5g, AO %.3f; albedo %.3f %.3f %.3f; indirect specular "
        "%.5g %.5g %.5g\n",
        imagePixel.x, imagePixel.y, p.diffuse.x, p.diffuse.y, p.diffuse.z, p.ao, p.albedo.x, p.albedo.y,
        p.albedo.z, p.specular.x, p.specular.y, p.specular.z);
    std::printf("%-5s %-24s %7s %-29s %7s %7s %9s %6s %7s\n", "cone", "axis (world)", "weight", "radiance",
                "opacity", "near", "wall at", "steps", "fill");
    for (std::size_t i = 0; i < p.cones.size(); ++i) {
        const gi::ConeProbe::Cone& c = p.cones[i];
        const bool specular = p.specularTraced && i + 1 == p.cones.size();
        const std::string name = specular ? "spec" : std::to_string(i);
        char axis[64], radiance[64], wall[32];
        std::snprintf(axis, sizeof(axis), "%6.3f %6.3f %6.3f", c.direction.x, c.direction.y, c.direction.z);
        std::snprintf(radiance, sizeof(radiance), "%9.4g %9.4g %9.4g", c.radiance.x, c.radiance.y,
                      c.radiance.z);
        if (c.wallDistance > 0.0f)
            std::snprintf(wall, sizeof(wall), "%9.4g", c.wallDistance);
        else
            std::snprintf(wall, sizeof(wall), "%9s", "none");
        std::printf("%-5s %-24s %7.4f %-29s %7.3f %7.3f %s %6d %7.3f\n", name.c_str(), axis, c.weight,
                    radiance, c.opacity, c.nearField, wall, c.steps, c.wallFill);
    }
    std::printf("diffuse cones of %.1f degrees, specular cone of %.1f degrees\n", glm::degrees(p.apertureRad),
                glm::degrees(p.specularApertureRad));
    if (p.stepsCone < 0) return;
    const bool specular = p.specularTraced && p.stepsCone + 1 == static_cast<int>(p.cones.size());
    const std::string name = specular ? "the specular cone" : "cone " + std::to_string(p.stepsCone);
    if (p.quadrants == 0) {
        std::printf("%s did not march: its near field filled it\n", name.c_str());
        return;
    }
    std::printf(
        "%s, step by step (%d steps%s; opacity and light, premultiplied (mean of r, g, b), so far, "
        "per quadrant; * still gathering):\n",
        name.c_str(), p.stepsMarched,
        p.stepsMarched > static_cast<int>(p.steps.size())
            ? (", the first " + std::to_string(p.steps.size()) + " shown").c_str()
            : "");
    std::printf("%-4s %9s %6s %9s  %-36s %-40s\n", "step", "distance", "level", "diameter", "opacity",
                "light");
    for (std::size_t i = 0; i < p.steps.size(); ++i) {
        const gi::ConeProbe::Step& s = p.steps[i];
        std::string opacity, light;
        for (int q = 0; q < p.quadrants; ++q) {
            char o[16], l[16];
            std::snprintf(o, sizeof(o), "%7.3f%c ", s.opacity[q], (s.open >> q) & 1u ? '*' : ' ');
            std::snprintf(l, sizeof(l), "%9.4g ", s.light[q]);
            opacity += o;
            light += l;
        }
        std::printf("%-4zu %9.4g %6.2f %9.4g  %-36s %-40s\n", i, s.distance, s.level, s.diameter,
                    opacity.c_str(), light.c_str());
    }
    std::string walls, fill;
    for (int q = 0; q < p.quadrants; ++q) {
        char w[16], f[16];
        if (p.quadrantWalls[q] > 0.0f)
            std::snprintf(w, sizeof(w), "%.4g ", p.quadrantWalls[q]);
        else
            std::snprintf(w, sizeof(w), "none ");
        std::snprintf(f, sizeof(f), "%.3f ", p.quadrantFill[q]);
        walls += w;
        fill += f;
    }
    std::printf("walls at (per quadrant): %s; wall fill: %s\n", walls.c_str(), fill.c_str());
}

// Each diffuse cone of the probe beside the ideal cone tracer's exact mean radiance for it (the cone set and
// aperture the trace used, the same tangent frame, the scene's exact surfaces): where the voxel estimate
// loses or adds light, cone by cone.
void printIdealCones(const scene::Scene& s, const scene::Camera& cam, const gi::ConeProbe& p,
                     glm::ivec2 imagePixel, int width, int height, int rays) {
    std::vector<glm::vec4> cones(p.cones.size() - (p.specularTraced ? 1 : 0));
    gi::GiPass::coneSet(static_cast<int>(cones.size()), p.apertureRad, cones.data());
    const cpu::RayTracer rt(s);
    const auto ideal =
        cpu::idealConesAtPixel(rt, cpu::ReferenceCamera::from(cam, width, height), imagePixel.x, imagePixel.y,
                               width, height, cones, p.apertureRad, rays);
    if (!ideal) {
        std::printf("ideal cones: the CPU's ray through pixel %d,%d meets no surface\n", imagePixel.x,
                    imagePixel.y);
        return;
    }
    const auto luminance = [](const glm::dvec3& c) { return 0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z; };
    std::printf("%-5s %-29s %-29s %7s\n", "cone", "radiance", "ideal radiance", "ratio");
    glm::dvec3 sum(0.0);
    for (size_t i = 0; i < cones.size(); ++i) {
        const glm::dvec3 traced(p.cones[i].radiance), exact = ideal->radiance(i);
        sum += static_cast<double>(cones[i].w) * exact;
        const double l = luminance(exact);
        char ratio[16] = "-";
        if (l > 0.0) std::snprintf(ratio, sizeof(ratio), "%.3f", luminance(traced) / l);
        std::printf("%-5zu %9.4g %9.4g %9.4g %9.4g %9.4g %9.4g %7s\n", i, traced.x, traced.y, traced.z,
                    exact.x, exact.y, exact.z, ratio);
    }
    const glm::dvec3 diffuse = glm::dvec3(ideal->albedo) / glm::pi<double>() * sum;
    std::printf("ideal indirect diffuse %.5g %.5g %.5g (%d rays a cone); the trace's %.5g %.5g %.5g\n",
                diffuse.x, diffuse.y, diffuse.z, rays, p.diffuse.x, p.diffuse.y, p.diffuse.z);
}

}  // namespace

int runRender(const RenderOptions& o) {
    const std::string ext = std::filesystem::path(o.out).extension().string();
    if (ext != ".png" && ext != ".hdr")
        throw std::invalid_argument(o.out + ": output must end in .png or .hdr");
    cpu::checkWritable(o.out);  // before the render, not after it
    const frame::View view = *frame::parseView(o.view);
    std::optional<glm::ivec2> probe;
    if (!o.probe.empty()) probe = parseProbePixel(o.probe, o.common.width, o.common.height);
    if (o.probeIdeal > 0 && !probe) throw std::invalid_argument("--probe-ideal goes with --probe X,Y");
    if (o.probeSteps >= 0 && !probe) throw std::invalid_argument("--probe-steps goes with --probe X,Y");
    scene::Scene s = loadAll(o.common);
    // The ideal cones trace the scene as loaded, which a moving scene stays only while one frame is drawn.
    if (o.probeIdeal > 0 && !s.rig.empty() && (o.frames > 1 || o.ui))
        throw std::invalid_argument(
            "--probe-ideal traces the scene as loaded: not with --frames or --ui on an animated scene");
    platform::HeadlessContext ctx(platform::parseEglPlatform(o.common.egl));
    frame::Renderer renderer(ctx.info(), s);
    frame::applyOptions(o.common.frame, renderer, false);
    if (probe) {
        // A probe records one pixel's cones as the full trace traces them; the adaptive default interpolates
        // most pixels.
        if (!o.common.frame.given.count("trace")) renderer.gi().settings.sampling = gi::TraceSampling::Full;
        const gi::GiSettings& gi = renderer.gi().settings;
        if (!gi.enabled) throw std::invalid_argument("--probe needs GI on (--gi off traces no cones)");
        if (gi.sampling != gi::TraceSampling::Full || gi.spreadFrames > 1)
            throw std::invalid_argument(
                "--probe needs the full-resolution trace, each pixel traced every frame "
                "(--trace full, not --spread)");
        const int cones = std::clamp(gi.coneCount, 1, static_cast<int>(gpu::kMaxCones));
        if (o.probeSteps > cones || (o.probeSteps == cones && !gi.specular))
            throw std::invalid_argument("--probe-steps " + std::to_string(o.probeSteps) +
                                        ": the cones are 0.." + std::to_string(cones - 1) +
                                        (gi.specular ? " and " + std::to_string(cones) + " (the specular one)"
                                                     : std::string(" (--specular off)")));
        // Cast as rays, a diffuse cone has no march to record; the specular cone is still marched.
        if (o.probeSteps >= 0 && o.probeSteps < cones && gi.coneRays > 0)
            throw std::invalid_argument(
                "--probe-steps " + std::to_string(o.probeSteps) +
                ": the diffuse cones are cast as rays, not marched (--cone-rays 0 marches them" +
                (gi.specular ? "; " + std::to_string(cones) + " is the specular cone's march)"
                             : std::string(")")));
        // The trace's pixels are GL's, y up.
        renderer.gi().setProbe(glm::ivec2(probe->x, o.common.height - 1 - probe->y),
                               o.probeSteps >= 0 ? std::optional<int>(o.probeSteps) : std::nullopt);
    }
    if (o.coneRing >= 0) {
        if (!renderer.gi().settings.enabled)
            throw std::invalid_argument("--cone-ring needs GI on (--gi off traces no cones)");
        const int rings = gi::GiPass::coneRings(renderer.gi().settings.coneCount);
        if (o.coneRing >= rings)
            throw std::invalid_argument("--cone-ring " + std::to_string(o.coneRing) + ": a set of " +
                                        std::to_string(renderer.gi().settings.coneCount) +
                                        " cones has rings 0.." + std::to_string(rings - 1));
        renderer.gi().setConeRing(o.coneRing);
    }
    const scene::Camera cam = pickCamera(o.common, s);
    std::unique_ptr<ui::ImGuiLayer> ui;
    PanelState panel;
    panel.view = view;
    panel.cameraPosition = cam.position;
    for (const auto& c : s.cameras) panel.cameraNames.push_back(c.name);
    if (o.ui) ui = std::make_unique<ui::ImGuiLayer>(nullptr);
    frame::FrameInput in;
    in.camera = frame::makeCameraView(cam, o.common.width, o.common.height);
    in.width = o.common.width;
    in.height = o.common.height;
    in.view = view;
    // With the panel, one more frame so that its timing table has a finished frame to show.
    const int frames = ui ? std::max(o.frames, 2) : o.frames;
    // An animated scene steps 1/30 s per frame from --time; the image is the last frame's.
    const double start = o.common.time.value_or(0.0);
    for (int f = 0; f < frames; ++f) {
        // Several frames of an animated scene are all on the clock (the first at --time, or 0 s); one frame
        // shows the file as --time posed it at load (without --time, its nodes' own transforms).
        if (!s.rig.empty() && (f > 0 || frames > 1)) {
            advanceScene(s, renderer, start + f * kFrameStep, o.common.frame.pose);
            if (!s.rig.cameras.empty())
                in.camera = frame::makeCameraView(pickCamera(o.common, s), o.common.width, o.common.height);
        }
        frame::Renderer::Overlay overlay;
        if (ui)
            overlay = [&](GLuint fbo, int w, int h) {
                ui->beginFrame(w, h, 1.0f / 60.0f);
                drawPanel(renderer, panel);
                ui->render(fbo, w, h);
            };
        renderer.render(in, overlay);
    }
    checkGlErrors(ctx.debug());
    writeOutput(o.out, renderer);
    if (probe) printProbe(renderer.gi().lastProbe(), *probe);
    if (probe && o.probeIdeal > 0 && renderer.gi().lastProbe())
        printIdealCones(s, cam, *renderer.gi().lastProbe(), *probe, o.common.width, o.common.height,
                        o.probeIdeal);
    if (!o.common.quiet) std::printf("%s\n", std::filesystem::absolute(o.out).string().c_str());
    return 0;
}

int runView(const ViewOptions& o) {
    if (!o.screenshot.empty()) cpu::checkWritable(o.screenshot);
    scene::Scene s = loadAll(o.common);
    platform::Window window(o.common.width, o.common.height,
                            "svogi - " + std::filesystem::path(o.common.scene).filename().string());
    frame::Renderer renderer(window.info(), s);
    const std::string chosen = frame::applyOptions(o.common.frame, renderer, true);
    if (!chosen.empty()) spdlog::info("{}", chosen);
    ui::ImGuiLayer ui(window.handle());

    PanelState panel;
    panel.chosen = chosen;
    for (const auto& c : s.cameras) panel.cameraNames.push_back(c.name);
    panel.cameraNames.push_back("free");
    FlyCamera fly;
    const scene::Camera start = pickCamera(o.common, s);
    fly.setFrom(start);
    fly.speed = std::max(0.5f, 0.08f * glm::length(s.bounds.size()));
    panel.cameraIndex = static_cast<int>(panel.cameraNames.size()) - 1;
    for (size_t i = 0; i < s.cameras.size(); ++i)
        if (s.cameras[i].name == start.name && !o.common.eye) panel.cameraIndex = static_cast<int>(i);

    panel.time = o.common.time.value_or(0.0);
    bool f5Down = false;
    auto last = std::chrono::steady_clock::now();
    std::vector<float> intervals;  // seconds between frames, for the closing line
    for (int frame = 0; !window.shouldClose() && (o.frames == 0 || frame < o.frames); ++frame) {
        window.pollEvents();
        const auto now = std::chrono::steady_clock::now();
        const float dt = std::chrono::duration<float>(now - last).count();
        last = now;
        if (frame > 1) intervals.push_back(dt);  // the first two include start-up

        // The scene clock: every animation at once, looping over the longest.
        if (!s.rig.empty() && (panel.playing || panel.timeChanged)) {
            if (panel.playing && !panel.timeChanged) panel.time += dt * panel.speed;
            if (s.animationDuration > 0.0) panel.time = std::fmod(panel.time, s.animationDuration);
            advanceScene(s, renderer, panel.time, o.common.frame.pose);
            panel.timeChanged = false;
        }
        if (panel.cameraChanged && panel.cameraIndex < static_cast<int>(s.cameras.size()))
            fly.setFrom(s.cameras[static_cast<size_t>(panel.cameraIndex)]);
        panel.cameraChanged = false;
        if (fly.update(window.handle(), dt, !ui.wantsMouse(), !ui.wantsKeyboard()))
            panel.cameraIndex = static_cast<int>(panel.cameraNames.size()) - 1;  // free
        const bool f5 = glfwGetKey(window.handle(), GLFW_KEY_F5) == GLFW_PRESS;
        if ((f5 && !f5Down) || panel.reloadRequested) {
            const int failed = renderer.programs().reloadAll();
            panel.lastShaderMessage =
                failed ? std::to_string(failed) + " program(s) failed; kept the last good ones (see log)"
                       : "shaders reloaded";
            panel.reloadRequested = false;
        }
        f5Down = f5;

        int w = 0, h = 0;
        window.framebufferSize(w, h);
        if (w <= 0 || h <= 0) continue;  // minimised
        frame::FrameInput in;
        in.camera =
            frame::lookAtView(fly.position, fly.position + fly.forward(), fly.yfov, w, h, start.znear);
        in.width = w;
        in.height = h;
        in.view = panel.view;
        panel.cameraPosition = fly.position;
        renderer.render(in, [&](GLuint fbo, int fw, int fh) {
            ui.beginFrame(fw, fh, dt);
            drawPanel(renderer, panel);
            ui.render(fbo, fw, fh);
        });
        glBlitNamedFramebuffer(renderer.outputFramebuffer(), 0, 0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT,
                               GL_NEAREST);
        if (!o.screenshot.empty() && o.frames > 0 && frame + 1 == o.frames)
            cpu::writePng(o.screenshot, gl::readRgba8(renderer.output()));
        window.swapBuffers();
    }
    if (!intervals.empty()) {
        std::nth_element(intervals.begin(), intervals.begin() + intervals.size() / 2, intervals.end());
        const float median = intervals[intervals.size() / 2];
        spdlog::info("view: {} frames, median {:.0f} ms a frame ({:.2f} frames a second)", intervals.size(),
                     1000.0f * median, median > 0.0f ? 1.0f / median : 0.0f);
    }
    checkGlErrors(window.debug());
    return 0;
}

int runBench(const BenchOptions& o) {
    if (!o.json.empty()) cpu::checkWritable(o.json);
    scene::Scene s = loadAll(o.common);
    platform::HeadlessContext ctx(platform::parseEglPlatform(o.common.egl));
    frame::Renderer renderer(ctx.info(), s);
    frame::applyOptions(o.common.frame, renderer, false);
    const scene::Camera cam = pickCamera(o.common, s);
    frame::FrameInput in;
    in.camera = frame::makeCameraView(cam, o.common.width, o.common.height);
    in.width = o.common.width;
    in.height = o.common.height;
    // --animate: the scene clock runs 1/30 s per frame (warm-up frames included), so that every timed
    // frame rebuilds a moved scene; posing and uploading it is the `animate` stage.
    const double start = o.common.time.value_or(0.0);
    int clock = 0;
    const auto animate = [&] {
        return o.animate && !s.rig.empty()
                   ? advanceScene(s, renderer, start + ++clock * kFrameStep, o.common.frame.pose)
                   : 0.0;
    };
    for (int f = 0; f < o.warmup; ++f) {
        animate();
        renderer.render(in);
    }
    renderer.profiler().clearHistory();
    const auto isRebuildStage = [](const std::string& stage) {  // the octree's stages
        return std::find(voxel::kRebuildStages.begin(), voxel::kRebuildStages.end(), stage) !=
               voxel::kRebuildStages.end();
    };
    std::vector<double> frameMs, rebuildMs, animateMs;
    for (int f = 0; f < o.frames; ++f) {
        const double posed = animate();
        renderer.render(in);
        if (o.animate) animateMs.push_back(posed);
        double total = posed, rebuild = 0.0;
        for (const auto& [n, ms] : renderer.profiler().lastFrame()) {
            total += ms;
            if (isRebuildStage(n)) rebuild += ms;
        }
        frameMs.push_back(total);
        rebuildMs.push_back(rebuild);
    }
    // The timed frames' stages, before the counted frame (which is slower) joins the profiler's history.
    std::vector<std::pair<std::string, platform::TimingStats>> stages;
    for (const auto& name : renderer.profiler().names())
        stages.emplace_back(name, renderer.profiler().stats(name));
    gi::TraceCosts costs;
    if (o.count && renderer.gi().settings.enabled) {  // after the timed frames: counting costs time
        renderer.gi().setCounting(true);
        renderer.render(in);
        renderer.gi().setCounting(false);
        costs = renderer.gi().lastCosts();
    }
    // Per program of the rebuild: the median over these frames of its dispatches' summed time.
    std::map<std::string, std::vector<double>> dispatchMs;
    std::map<std::string, int> dispatchCalls;
    std::vector<double> timedRebuildMs;
    if (o.dispatchFrames > 0) {
        platform::DispatchTimer& timer = renderer.octree().dispatchTimer();
        timer.enabled = true;
        timer.takeLast();
        // The scene clock stays where the timed frames left it (scene_time), and the tree is rebuilt anyway.
        for (int f = 0; f < o.dispatchFrames; ++f) {
            renderer.render(in);
            const auto programs = timer.takeLast();
            if (programs.empty()) continue;  // the tree was not rebuilt this frame
            double rebuild = 0.0;
            for (const auto& [n, ms] : renderer.profiler().lastFrame())
                if (isRebuildStage(n)) rebuild += ms;
            timedRebuildMs.push_back(rebuild);
            for (const auto& [program, e] : programs) {
                dispatchMs[program].push_back(e.ms);
                dispatchCalls[program] = e.calls;
            }
        }
        timer.enabled = false;
    }
    checkGlErrors(ctx.debug());

    const auto& st = renderer.octree().stats();
    const auto mem = renderer.octree().memory();
    nlohmann::json j;
    j["scene"] = o.common.scene;
    j["device"] = ctx.info().renderer;
    j["gl_version"] = ctx.info().version;
    j["size"] = std::to_string(o.common.width) + "x" + std::to_string(o.common.height);
    j["resolution"] = 1 << st.levels;
    j["levels"] = st.levels;
    j["frames"] = o.frames;
    j["scene_time"] = {{"start_s", start}, {"end_s", start + clock * kFrameStep}};
    j["warmup"] = o.warmup;
    j["triangles"] = s.triangleCount();
    j["fragments"] = st.fragments;
    j["batches"] = st.batches;
    j["nodes"] = st.nodes;
    j["nodes_per_level"] = st.nodesPerLevel;
    j["memory_mb"] = {{"dense_texture", mem.denseTexture},
                      {"full_octree", mem.fullOctree},
                      {"fragment_list", mem.fragmentList},
                      {"svo", mem.svo},
                      {"top_map", mem.topMap},
                      {"working", mem.working}};
    for (const auto& part : renderer.octree().workingSet())
        j["memory_mb"]["working_parts"][part.name] = static_cast<double>(part.bytes) / (1 << 20);
    j["voxelizer"] = st.voxelizer;
    j["voxelize_tiles"] = st.voxelizeTiles;
    j["spilled_leaves"] = st.spilledLeaves;  // leaves past the packed sums' 257 fragments
    j["settings"] = {{"octree", settingsJson(renderer.octree().settings)},
                     {"gi", settingsJson(renderer.gi().settings)},
                     {"shadow", settingsJson(renderer.shadow().settings)},
                     {"tone_map", settingsJson(renderer.toneMap().settings)},
                     {"sun", settingsJson(renderer.sun)}};
    j["timer"] = renderer.profiler().usesTimerQueries() ? "GL_TIME_ELAPSED" : "glFinish + wall clock";
    if (!o.common.quiet) {
        std::printf("%s at %d^3 on %s: %zu triangles, %llu fragments (%d batch), %llu nodes\n",
                    o.common.scene.c_str(), 1 << st.levels, ctx.info().renderer.c_str(), s.triangleCount(),
                    static_cast<unsigned long long>(st.fragments), st.batches,
                    static_cast<unsigned long long>(st.nodes));
        std::printf("memory MB: dense %.1f, full octree %.1f, fragment list %.1f, SVO %.1f, working %.1f\n",
                    mem.denseTexture, mem.fullOctree, mem.fragmentList, mem.svo, mem.working);
        std::printf("voxelizer: %s\n", st.voxelizer);
        std::printf("%-16s %10s %10s %10s\n", "stage", "median ms", "min ms", "max ms");
    }
    auto row = [&](const std::string& name, const platform::TimingStats& stats) {
        if (!o.common.quiet)
            std::printf("%-16s %10.2f %10.2f %10.2f\n", name.c_str(), stats.median, stats.min, stats.max);
        j["stage_ms"][name] = {{"median", stats.median}, {"min", stats.min}, {"max", stats.max}};
    };
    for (const auto& [name, stats] : stages) row(name, stats);
    auto statsOf = [](std::vector<double> v) {
        std::sort(v.begin(), v.end());
        platform::TimingStats t;
        t.min = v.front();
        t.max = v.back();
        t.median = v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
        return t;
    };
    if (!animateMs.empty()) row("animate", statsOf(animateMs));
    row("rebuild", statsOf(rebuildMs));
    row("frame", statsOf(frameMs));
    j["animated"] = o.animate && !s.rig.empty();
    if (!dispatchMs.empty()) {
        std::vector<std::pair<double, std::string>> order;
        for (const auto& [program, ms] : dispatchMs) order.emplace_back(statsOf(ms).median, program);
        std::sort(order.rbegin(), order.rend());
        const double rebuild = statsOf(timedRebuildMs).median;
        const int frames = static_cast<int>(timedRebuildMs.size());  // those that rebuilt the tree
        j["rebuild_dispatch_ms"]["frames"] = frames;
        j["rebuild_dispatch_ms"]["rebuild"] = rebuild;  // the same frames' rebuild stages, dispatches timed
        if (!o.common.quiet)
            std::printf("rebuild by program (%d frames, each dispatch timed; their rebuild %.1f ms)\n",
                        frames, rebuild);
        for (const auto& [median, program] : order) {
            j["rebuild_dispatch_ms"]["programs"][program] = {{"median", median},
                                                             {"calls", dispatchCalls[program]}};
            if (!o.common.quiet)
                std::printf("  %-44s %10.2f ms %5d calls\n", program.c_str(), median, dispatchCalls[program]);
        }
    }
    if (o.count && costs.pixels > 0) {
        auto kind = [](const gi::TraceCosts::Kind& k) {
            return nlohmann::json{
                {"steps", k.steps},        {"descents", k.descents},       {"levels_descended", k.levels},
                {"octree_words", k.words}, {"texture_fetches", k.fetches}, {"octree_samples", k.samples}};
        };
        j["counts_per_traced_pixel"] = {{"pixels", costs.pixels},
                                        {"surface_pixels", costs.surfacePixels},
                                        {"diffuse", kind(costs.diffuse)},
                                        {"specular", kind(costs.specular)}};
        if (!o.common.quiet) {
            std::printf("traced %llu of %llu surface pixels (%.1f %%)\n",
                        static_cast<unsigned long long>(costs.pixels),
                        static_cast<unsigned long long>(costs.surfacePixels),
                        100.0 * static_cast<double>(costs.pixels) /
                            static_cast<double>(std::max<std::uint64_t>(costs.surfacePixels, 1)));
            std::printf("per traced pixel (%llu pixels)  %10s %10s %10s %10s %12s %10s\n",
                        static_cast<unsigned long long>(costs.pixels), "steps", "samples", "descents",
                        "levels", "words", "fetches");
            for (const auto& [name, k] :
                 {std::pair{"diffuse", costs.diffuse}, std::pair{"specular", costs.specular}})
                std::printf("  %-28s %10.1f %10.1f %10.1f %10.1f %12.1f %10.1f\n", name, k.steps, k.samples,
                            k.descents, k.levels, k.words, k.fetches);
        }
    }
    if (!o.json.empty()) {
        const std::filesystem::path p(o.json);
        if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
        const std::string text = j.dump(2) + "\n";
        cpu::writeFileAtomically(p, std::vector<unsigned char>(text.begin(), text.end()));
        if (!o.common.quiet) std::printf("%s\n", std::filesystem::absolute(p).string().c_str());
    }
    return 0;
}

}  // namespace svogi::app

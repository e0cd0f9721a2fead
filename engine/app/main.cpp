// svogi: real-time global illumination with a sparse voxel octree and voxel cone tracing.
#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <exception>

#include "app/Commands.h"
#include "app/SettingsCli.h"

using namespace svogi;

namespace {

// A message for a terminal: control characters and bytes that are not UTF-8 (a garbage file name, a JSON
// string from a hostile file) as \xNN, so that nothing raw reaches the terminal.
std::string printable(const std::string& s) {
    std::string out;
    const auto hex = [&](unsigned char c) {
        static const char* digits = "0123456789abcdef";
        out += "\\x";
        out += digits[c >> 4];
        out += digits[c & 15];
    };
    for (std::size_t i = 0; i < s.size();) {
        const auto c = static_cast<unsigned char>(s[i]);
        std::size_t len = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
        bool ok = len > 0 && i + len <= s.size();
        for (std::size_t k = 1; ok && k < len; ++k) ok = (static_cast<unsigned char>(s[i + k]) >> 6) == 2;
        if (ok && len == 1 && (c < 0x20 || c == 0x7f)) ok = false;
        if (!ok) {
            hex(c);
            ++i;
            continue;
        }
        out.append(s, i, len);
        i += len;
    }
    return out;
}

std::string defaultScene() {
    return std::string(SVOGI_SOURCE_DIR) + "/assets/sponza/Sponza.gltf";
}

struct CommonStrings {
    std::string size, eye, target, sun;
};

void addCommon(CLI::App* cmd, app::CommonOptions& o, CommonStrings& s) {
    cmd->add_option("scene", o.scene, "glTF 2.0 scene (.gltf or .glb)")
        ->default_str("assets/sponza/Sponza.gltf");
    cmd->add_option("--size", s.size,
                    "output size WxH, 1.." + std::to_string(app::kMaxOutputSide) + " pixels per side");
    cmd->add_option("--camera", o.camera, "name of a glTF camera in the scene");
    cmd->add_option("--eye", s.eye, "camera position X,Y,Z (with --target)");
    cmd->add_option("--target", s.target, "point the camera looks at X,Y,Z (with --eye)");
    cmd->add_option("--fov", o.fovDeg, "vertical field of view in degrees (default: the camera's)")
        ->check(CLI::Range(1.0f, 179.0f));
    cmd->add_option("--sun", s.sun, "sun as AZIMUTH,ELEVATION,LUX (degrees, degrees, lux)");
    cmd->add_option(
        "--add", o.add,
        "another glTF file in the scene, FILE or FILE@X,Y,Z[,SCALE] (placed: moved by X,Y,Z, scaled "
        "by SCALE); repeatable. Its lights, cameras and animations join the scene's");
    cmd->add_option("--time", o.time,
                    "scene time in seconds: every node an animation targets is posed as it is then (times "
                    "past an animation's keys hold its first or last)")
        ->check(CLI::Range(0.0, 1e9));
    app::addSettingsOptions(cmd, o.frame.octree, "Octree");
    app::addSettingsOptions(cmd, o.frame.gi, "Global illumination");
    app::addSettingsOptions(cmd, o.frame, "Global illumination");
    app::addSettingsOptions(cmd, o.frame.shadow, "Shadow map");
    app::addSettingsOptions(cmd, o.frame.toneMap, "Tone mapping");
    app::addSettingsOptions(cmd, o.frame.voxelDebug, "Octree debug view");
    cmd->add_option("--egl", o.egl, "headless EGL platform: auto, surfaceless or device")
        ->check(CLI::IsMember({"auto", "surfaceless", "device"}));
}

void finishCommon(app::CommonOptions& o, const CommonStrings& s) {
    if (o.scene.empty()) o.scene = defaultScene();
    if (!s.size.empty()) app::parseSize(s.size, o.width, o.height);
    if (!s.eye.empty()) o.eye = app::parseVec3(s.eye, "--eye");
    if (!s.target.empty()) o.target = app::parseVec3(s.target, "--target");
    if (o.eye.has_value() != o.target.has_value())
        throw std::invalid_argument("--eye and --target go together");
    if (o.eye && !o.camera.empty())
        throw std::invalid_argument("--camera cannot be combined with --eye/--target");
    if (o.eye && glm::length(*o.target - *o.eye) < 1e-6f)
        throw std::invalid_argument("--eye and --target are the same point: the camera has no direction");
    if (!s.sun.empty()) o.frame.sun = frame::parseSun(s.sun);
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App cli{"svogi: sparse voxel octree global illumination (voxel cone tracing) on OpenGL 4.5"};
    cli.require_subcommand(1);
    cli.fallthrough();  // --log-level may follow the subcommand
    std::string logLevel = "info";
    bool quiet = false;
    cli.add_flag("--quiet", quiet,
                 "print nothing on stdout (render and bench print the files they wrote) but the cones "
                 "--probe asks for");
    cli.add_option("--log-level", logLevel, "trace, debug, info, warn, error or off")
        ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}));

    app::RenderOptions render;
    CommonStrings renderStrings;
    CLI::App* renderCmd =
        cli.add_subcommand("render", "render one view headless (EGL) to a PNG or Radiance HDR file");
    addCommon(renderCmd, render.common, renderStrings);
    renderCmd
        ->add_option("--out", render.out,
                     "output file: .png (tone mapped, sRGB) or .hdr (linear, exposure 1)")
        ->required();
    std::string viewHelp = "what to show:";
    for (const auto& v : frame::kViews)
        viewHelp += std::string("\n  ") + v.name + (v.takesLevel ? "[:K]" : "") + ": " + v.help;
    renderCmd->add_option("--view", render.view, viewHelp);
    renderCmd
        ->add_option("--frames", render.frames,
                     "frames to render before writing the last (an animated scene steps 1/30 s per frame "
                     "from --time)")
        ->check(CLI::Range(1, 100000));
    renderCmd->add_flag("--ui", render.ui, "draw the ImGui panel into the image");
    renderCmd->add_option(
        "--probe", render.probe,
        "X,Y: print the cones of that pixel (from the image's top left): each one's direction, "
        "weight, radiance, opacity, near field, wall and steps (the full-resolution trace)");
    renderCmd
        ->add_option("--probe-ideal", render.probeIdeal,
                     "with --probe: beside each cone its exact mean radiance from this many rays (the ideal "
                     "cone tracer on the CPU; the scene as loaded)")
        ->check(CLI::Range(1, 1 << 20));
    renderCmd
        ->add_option(
            "--probe-steps", render.probeSteps,
            "with --probe: that cone's march step by step (0 the first diffuse cone; the cone count: "
            "the specular one): distance, level, and each quadrant's opacity and light so far, then "
            "its walls and wall fill")
        ->check(CLI::Range(0, 64));
    renderCmd
        ->add_option("--cone-ring", render.coneRing,
                     "trace only that ring of the diffuse cones (0 the centre cone, 1 the inner ring, 2 the "
                     "outer one; a set of up to 8 cones has the centre cone and one ring): its share of the "
                     "indirect light, the rings' images adding up to the whole")
        ->check(CLI::Range(0, 2));

    app::ViewOptions view;
    CommonStrings viewStrings;
    CLI::App* viewCmd =
        cli.add_subcommand("view", "interactive window: WASD + right mouse to fly, F5 reloads shaders");
    addCommon(viewCmd, view.common, viewStrings);
    viewCmd->add_option("--frames", view.frames, "close after this many frames (0: run until closed)")
        ->check(CLI::NonNegativeNumber);
    viewCmd->add_option("--screenshot", view.screenshot, "PNG written after the last frame");

    app::BenchOptions bench;
    CommonStrings benchStrings;
    CLI::App* benchCmd =
        cli.add_subcommand("bench", "time every pass over many frames; prints a table, writes JSON");
    addCommon(benchCmd, bench.common, benchStrings);
    benchCmd->add_option("--frames", bench.frames, "timed frames")->check(CLI::Range(1, 100000));
    benchCmd->add_option("--warmup", bench.warmup, "untimed frames first")->check(CLI::Range(0, 1000));
    benchCmd->add_option("--json", bench.json, "JSON output file");
    benchCmd->add_flag(
        "--count", bench.count,
        "after the timed frames, one frame with the trace's hardware-independent cost counters "
        "(per traced pixel: steps, quadrilinear octree samples, descents, levels descended, "
        "octree words, texture fetches)");
    benchCmd
        ->add_option(
            "--dispatch-times", bench.dispatchFrames,
            "after the timed frames, this many frames with each of the octree rebuild's dispatches timed "
            "(glFinish before and after each), summed per program (rebuild_dispatch_ms)")
        ->check(CLI::Range(1, 1000));
    benchCmd->add_flag(
        "--animate", bench.animate,
        "advance the scene clock 1/30 s per frame, so that every frame rebuilds a moving scene "
        "(stage_ms.animate: posing it and uploading what moved)");

    try {
        cli.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return cli.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return cli.exit(e);
    } catch (const CLI::ParseError& e) {
        std::fprintf(stderr, "svogi: %s (see --help)\n", printable(e.what()).c_str());
        return 2;
    }
    // Logs and GL messages go to stderr: stdout carries only what a command prints as its result.
    spdlog::set_default_logger(spdlog::stderr_color_mt("svogi"));
    spdlog::set_level(spdlog::level::from_str(logLevel));
    render.common.quiet = view.common.quiet = bench.common.quiet = quiet;
    spdlog::set_pattern("[%^%l%$] %v");
    // What the user set: the software-renderer preset of `view` and render's --probe leave those alone.
    const auto recordGiven = [](const CLI::App* cmd, frame::FrameOptions& frame) {
        for (const CLI::Option* opt : cmd->get_options())
            if (opt->count() > 0 && opt->get_name().rfind("--", 0) == 0)
                frame.given.insert(opt->get_name().substr(2));
    };
    try {
        if (*renderCmd) {
            finishCommon(render.common, renderStrings);
            recordGiven(renderCmd, render.common.frame);
            if (!frame::parseView(render.view))
                throw std::invalid_argument("unknown view '" + render.view + "'");
            return app::runRender(render);
        }
        if (*viewCmd) {
            finishCommon(view.common, viewStrings);
            recordGiven(viewCmd, view.common.frame);
            return app::runView(view);
        }
        if (*benchCmd) {
            finishCommon(bench.common, benchStrings);
            return app::runBench(bench);
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "svogi: error: %s\n", printable(e.what()).c_str());
        return 1;
    }
    return 0;
}

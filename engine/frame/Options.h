#pragma once
// What the command line sets, before a renderer exists, and how it reaches the passes: each pass's own
// settings struct (its table declares the option), plus the frame's own choices (the trace resolution, the
// sun).
#include <glm/glm.hpp>

#include <optional>
#include <set>
#include <string>

#include "frame/Renderer.h"
#include "gi/GiPass.h"
#include "render/ShadowPass.h"
#include "render/ToneMapPass.h"
#include "settings/Field.h"
#include "voxel/OctreeBuilder.h"
#include "voxel/VoxelDebugPass.h"

namespace svogi::frame {

enum class TraceResolution : std::uint32_t { Auto = 0, Full = 1, Half = 2, Adaptive = 3 };
enum class PoseOn : std::uint32_t { Auto = 0, Gpu = 1, Cpu = 2 };

struct FrameOptions {
    voxel::OctreeSettings octree;
    gi::GiSettings gi;
    render::ShadowSettings shadow;
    render::ToneMapSettings toneMap;
    voxel::VoxelDebugSettings voxelDebug;  // the voxels view (its level comes from voxels:K)
    TraceResolution trace = TraceResolution::Auto;
    PoseOn pose = PoseOn::Auto;
    std::optional<glm::vec3> sun;  // azimuth (deg), elevation (deg), illuminance (lux); else the scene's
    std::set<std::string> given;   // command-line option names the user set (without "--")

    static constexpr auto fields() {
        return std::tuple{
            settings::field<&FrameOptions::trace>(
                {.key = "trace",
                 .label = "trace resolution",
                 .help =
                     "which pixels are traced: full (all), half (every other one along each axis, "
                     "upsampled by depth and normal), adaptive (a coarse grid, refined where the light is "
                     "smooth, traced where not: --adaptive-levels, --adaptive-tolerance), or auto (half in "
                     "an interactive window on a software renderer, else the GI pass's default)",
                 .cli = "trace",
                 .choices = "auto|full|half|adaptive"}),
            settings::field<&FrameOptions::pose>(
                {.key = "pose",
                 .label = "animation posed on",
                 .help = "where an animated scene's vertices are posed each frame: gpu (a compute "
                         "pass writes the vertex buffer), cpu (scene::poseScene, then uploaded), "
                         "or auto (cpu on a software renderer, where it is the faster, else gpu)",
                 .cli = "pose",
                 .choices = "auto|gpu|cpu"})};
    }
};

// What `svogi view` uses on a software renderer unless told otherwise (applyOptions).
struct SoftwarePreset {
    int levels;
    gi::Footprint footprint;
    int cones;
    float apertureDeg;  // with its cone count: four cones of the default 45 degrees leave gaps between them
    int spreadFrames;
    bool levelBlend;
    int coneRays;  // 0: the cones marched, whose narrow footprint and nearest level are what this preset buys
};
inline constexpr SoftwarePreset kSoftwarePreset{7, gi::Footprint::Narrow, 4, 60.0f, 4, false, 0};

// "AZIMUTH,ELEVATION,LUX", each in SunSettings' range; throws std::invalid_argument naming --sun.
glm::vec3 parseSun(const std::string& text);

// Gives each pass its settings and the sun its override. `interactive` on a software renderer (`svogi view`
// on llvmpipe) also picks a cheaper frame where the user did not set the option: the trace at half
// resolution (--trace auto), a 128^3 octree, the narrow footprint, 4 cones of 60 degrees, the nearest level
// per sample, the trace spread over 4 frames and the cones marched (kSoftwarePreset). Returns a line that
// says what it chose, or an empty string.
std::string applyOptions(const FrameOptions& o, Renderer& r, bool interactive);

}  // namespace svogi::frame

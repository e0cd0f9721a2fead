#include "frame/Options.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace svogi::frame {

glm::vec3 parseSun(const std::string& text) {
    glm::vec3 v;
    char c1 = 0, c2 = 0, extra = 0;
    std::istringstream in(text);
    if (!(in >> v.x >> c1 >> v.y >> c2 >> v.z) || c1 != ',' || c2 != ',' || (in >> extra))
        throw std::invalid_argument("--sun '" + text + "' is not AZIMUTH,ELEVATION,LUX");
    // Each of the three against its field of SunSettings' table, found by key.
    std::string problem;
    settings::forEachField<SunSettings>([&](const auto& f) {
        const std::string key = f.meta.key;
        const float value = key == "azimuth_deg" ? v.x : key == "elevation_deg" ? v.y : v.z;
        if (key != "azimuth_deg" && key != "elevation_deg" && key != "illuminance") return;
        if (problem.empty() && !settings::inRange(f, value))
            problem = std::string(f.meta.label) + " " + settings::numberText(value) + " is outside " +
                      settings::rangeText(f);
    });
    if (!problem.empty()) throw std::invalid_argument("--sun '" + text + "': " + problem);
    return v;
}

std::string applyOptions(const FrameOptions& o, Renderer& r, bool interactive) {
    r.octree().settings = o.octree;
    r.gi().settings = o.gi;
    r.shadow().settings = o.shadow;
    r.toneMap().settings = o.toneMap;
    r.voxelDebug().settings = o.voxelDebug;
    if (o.sun) {
        r.sun.azimuthDeg = o.sun->x;
        r.sun.elevationDeg = o.sun->y;
        r.sun.illuminance = o.sun->z;
    }
    // Full-resolution cone tracing and a 256^3 rebuild take seconds per frame on a software renderer: keep a
    // window usable (docs/performance.md measures the preset).
    const bool preset = interactive && r.softwareRenderer();
    const bool autoHalf = o.trace == TraceResolution::Auto && preset;
    switch (o.trace) {
        case TraceResolution::Auto:
            if (autoHalf) r.gi().settings.sampling = gi::TraceSampling::Half;
            break;
        case TraceResolution::Full:
            r.gi().settings.sampling = gi::TraceSampling::Full;
            break;
        case TraceResolution::Half:
            r.gi().settings.sampling = gi::TraceSampling::Half;
            break;
        case TraceResolution::Adaptive:
            r.gi().settings.sampling = gi::TraceSampling::Adaptive;
            break;
    }
    std::vector<std::string> chose;
    if (autoHalf) chose.push_back("half-resolution trace (--trace)");
    if (preset && !o.given.count("resolution") && r.octree().settings.levels > kSoftwarePreset.levels) {
        r.octree().settings.levels = kSoftwarePreset.levels;
        chose.push_back(std::to_string(1 << kSoftwarePreset.levels) + "^3 octree (--resolution)");
    }
    if (preset && !o.given.count("footprint") && r.gi().settings.footprint != kSoftwarePreset.footprint) {
        r.gi().settings.footprint = kSoftwarePreset.footprint;
        chose.push_back("narrow footprint (--footprint)");
    }
    if (preset && !o.given.count("cones") && r.gi().settings.coneCount > kSoftwarePreset.cones) {
        r.gi().settings.coneCount = kSoftwarePreset.cones;
        const bool aperture = !o.given.count("aperture");
        if (aperture) r.gi().settings.apertureDeg = kSoftwarePreset.apertureDeg;
        chose.push_back(std::to_string(kSoftwarePreset.cones) + " cones" +
                        (aperture ? " of " + std::to_string(static_cast<int>(kSoftwarePreset.apertureDeg)) +
                                        " degrees (--cones, --aperture)"
                                  : " (--cones)"));
    }
    if (preset && !o.given.count("level-blend") && r.gi().settings.levelBlend != kSoftwarePreset.levelBlend) {
        r.gi().settings.levelBlend = kSoftwarePreset.levelBlend;
        chose.push_back("the nearest level per sample (--level-blend)");
    }
    if (preset && !o.given.count("cone-rays") && r.gi().settings.coneRays != kSoftwarePreset.coneRays) {
        r.gi().settings.coneRays = kSoftwarePreset.coneRays;
        chose.push_back("the cones marched (--cone-rays)");
    }
    if (preset && !o.given.count("spread") && r.gi().settings.spreadFrames < kSoftwarePreset.spreadFrames) {
        r.gi().settings.spreadFrames = kSoftwarePreset.spreadFrames;
        chose.push_back("trace spread over " + std::to_string(kSoftwarePreset.spreadFrames) +
                        " frames (--spread)");
    }
    if (chose.empty()) return "";
    std::string line = "software renderer: ";
    for (size_t i = 0; i < chose.size(); ++i) line += (i ? ", " : "") + chose[i];
    return line;
}

}  // namespace svogi::frame

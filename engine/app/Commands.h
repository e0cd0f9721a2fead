#pragma once
// The `svogi` subcommands. Each returns the process exit code; errors are thrown as exceptions with a
// one-line reason and reported by main.
#include <glm/glm.hpp>

#include <optional>
#include <string>

#include "frame/View.h"

namespace svogi::app {

struct CommonOptions {
    std::string scene;  // glTF file
    int width = 1280, height = 720;
    std::string camera;  // glTF camera name; empty: the scene's first, else a default
    std::optional<glm::vec3> eye, target;
    float fovDeg = 0.0f;  // 0: the camera's own
    std::string egl = "auto";
    std::string sunOverride;  // "azimuth,elevation,lux"
    int resolution = 256;     // octree leaf voxels per side of its cube (power of two, 32..2048)
    std::string voxelization = "conservative";  // or "thin"
    std::string gi = "on";                      // global illumination: on or off
    int cones = 0;                              // diffuse cones, 1..16 (0: the default)
    float apertureDeg = 0.0f;                   // diffuse cone aperture, degrees 10..120 (0: the default)
    std::string footprint = "wide";             // cone footprint per step: wide (4 samples) or narrow (1)
    std::string trace = "auto";  // cone-tracing resolution: full, half, or auto (half in view on software GL)
};

struct RenderOptions {
    CommonOptions common;
    std::string out;
    std::string view = "final";
    int frames = 1;
    bool ui = false;
};

struct ViewOptions {
    CommonOptions common;
    int frames = 0;          // 0: until the window closes
    std::string screenshot;  // written after the last frame, when set
};

struct BenchOptions {
    CommonOptions common;
    int frames = 20;
    int warmup = 3;
    std::string json;
};

int runRender(const RenderOptions& o);
int runView(const ViewOptions& o);
int runBench(const BenchOptions& o);

// Octree levels for a --resolution (a power of two from 32 to 2048); throws std::invalid_argument.
int levelsForResolution(int resolution);

// "1280x720" -> width, height; throws std::invalid_argument with the reason.
void parseSize(const std::string& s, int& width, int& height);
glm::vec3 parseVec3(const std::string& s, const char* what);

}  // namespace svogi::app

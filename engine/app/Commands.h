#pragma once
// The `svogi` subcommands. Each returns the process exit code; errors are thrown as exceptions with a
// one-line reason and reported by main.
#include <glm/glm.hpp>

#include <optional>
#include <string>
#include <vector>

#include "frame/Options.h"
#include "frame/View.h"

namespace svogi::app {

struct CommonOptions {
    std::string scene;  // glTF file
    int width = 1280, height = 720;
    std::string camera;  // glTF camera name; empty: the scene's first, else a default
    std::optional<glm::vec3> eye, target;
    float fovDeg = 0.0f;           // 0: the camera's own
    std::optional<double> time;    // seconds: the scene posed as its animations have it then
    std::vector<std::string> add;  // more files in the scene, each FILE or FILE@X,Y,Z[,SCALE]
    std::string egl = "auto";
    frame::FrameOptions frame;  // every pass's settings, --trace and --sun
    bool quiet = false;         // print nothing on stdout
};

struct RenderOptions {
    CommonOptions common;
    std::string out;
    std::string view = "final";
    int frames = 1;  // an animated scene steps 1/30 s per frame from --time
    bool ui = false;
    std::string probe;    // "X,Y": print that pixel's cones (image coordinates, from the top left)
    int probeIdeal = 0;   // with --probe: each cone's exact mean radiance beside it, rays a cone
    int probeSteps = -1;  // with --probe: that cone's march step by step (the cone count: the specular one)
    int coneRing = -1;    // >= 0: only that ring of the cone set is traced (GiPass::setConeRing)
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
    bool count = false;      // one more frame with the trace's cost counters (not timed)
    int dispatchFrames = 0;  // then this many frames with the rebuild's dispatches timed one by one
    bool animate = false;    // the scene clock runs 1/30 s per frame
};

int runRender(const RenderOptions& o);
int runView(const ViewOptions& o);
int runBench(const BenchOptions& o);

// The largest image side a command renders (a 8192^2 trace takes most of an hour on llvmpipe).
inline constexpr int kMaxOutputSide = 8192;

// "1280x720" -> width, height; throws std::invalid_argument with the reason.
void parseSize(const std::string& s, int& width, int& height);
glm::vec3 parseVec3(const std::string& s, const char* what);

}  // namespace svogi::app

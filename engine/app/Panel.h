#pragma once
// The ImGui panel of `svogi view` and `svogi render --ui`: timings, scene statistics, camera, view, and
// each pass's own settings section.
#include <string>
#include <vector>

#include "frame/Renderer.h"
#include "frame/View.h"

namespace svogi::app {

struct PanelState {
    frame::View view;
    std::vector<std::string> cameraNames;  // glTF cameras, then "free"
    int cameraIndex = 0;
    glm::vec3 cameraPosition{0.0f};
    bool cameraChanged = false;
    std::string lastShaderMessage;
    bool reloadRequested = false;
    std::string chosen;  // what the software-renderer preset picked (frame::applyOptions), shown on top
    // The scene clock (scenes with animations): every animation plays at once and loops over the longest.
    bool playing = true;
    float speed = 1.0f;
    double time = 0.0;         // seconds
    bool timeChanged = false;  // the slider moved it
};

void drawPanel(frame::Renderer& renderer, PanelState& state);

}  // namespace svogi::app

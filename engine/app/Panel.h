#pragma once
// The ImGui panel of `svogi view` and `svogi render --ui`: timings, scene statistics, camera, view, and
// each pass's own settings section.
#include <string>
#include <vector>

#include "render/Renderer.h"
#include "render/View.h"

namespace svogi::app {

struct PanelState {
    render::View view;
    std::vector<std::string> cameraNames;  // glTF cameras, then "free"
    int cameraIndex = 0;
    glm::vec3 cameraPosition{0.0f};
    bool cameraChanged = false;
    std::string lastShaderMessage;
    bool reloadRequested = false;
};

void drawPanel(render::Renderer& renderer, PanelState& state);

}  // namespace svogi::app

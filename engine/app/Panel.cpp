#include "app/Panel.h"

#include <imgui.h>

#include <algorithm>

namespace svogi::app {

void drawPanel(frame::Renderer& r, PanelState& s) {
    ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
    // A fixed size: an auto-fitting window is hidden on its first frame, and headless renders have only one.
    ImGui::SetNextWindowSize(ImVec2(380, std::max(200.0f, ImGui::GetIO().DisplaySize.y - 16)),
                             ImGuiCond_FirstUseEver);
    ImGui::Begin("svogi");
    if (!s.chosen.empty()) ImGui::TextWrapped("%s", s.chosen.c_str());
    const auto& prof = r.profiler();
    double total = 0.0;
    for (const auto& [name, ms] : prof.lastFrame()) total += ms;
    ImGui::Text("frame %.2f ms (%s)", total,
                prof.usesTimerQueries() ? "GPU timer queries" : "glFinish + wall clock");
    if (ImGui::BeginTable("passes", 3, ImGuiTableFlags_SizingStretchProp)) {
        ImGui::TableSetupColumn("pass");
        ImGui::TableSetupColumn("last ms");
        ImGui::TableSetupColumn("median ms");
        ImGui::TableHeadersRow();
        for (const auto& [name, ms] : prof.lastFrame()) {
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(name.c_str());
            ImGui::TableNextColumn();
            ImGui::Text("%.2f", ms);
            ImGui::TableNextColumn();
            ImGui::Text("%.2f", prof.stats(name).median);
        }
        ImGui::EndTable();
    }
    if (ImGui::CollapsingHeader("Scene", ImGuiTreeNodeFlags_DefaultOpen)) {
        const auto& sc = r.scene();
        ImGui::Text("%s", sc.path.filename().string().c_str());
        ImGui::Text("%zu triangles, %zu primitives, %zu materials", sc.triangleCount(), sc.primitiveCount,
                    sc.materials.size());
        ImGui::Text("%zu images (%.0f MiB on GPU), %zu lights, %zu cameras", sc.images.size(),
                    r.sceneGpu().textureBytes() / 1048576.0, sc.lights.size(), sc.cameras.size());
        const auto b = sc.bounds;
        ImGui::Text("bounds (%.2f %.2f %.2f)..(%.2f %.2f %.2f)", b.min.x, b.min.y, b.min.z, b.max.x, b.max.y,
                    b.max.z);
        if (sc.animationCount > 0) {
            ImGui::TextWrapped(
                "%zu animation(s), %.2f s, playing together; %zu moving meshes, %zu lights, %zu cameras",
                sc.animationCount, sc.animationDuration, sc.rig.meshes.size(), sc.rig.lights.size(),
                sc.rig.cameras.size());
            for (const auto& a : sc.animations) ImGui::BulletText("%s: %.2f s", a.name.c_str(), a.duration);
            ImGui::Checkbox("play", &s.playing);
            ImGui::SameLine();
            ImGui::SetNextItemWidth(120);
            ImGui::SliderFloat("speed", &s.speed, 0.05f, 4.0f, "%.2fx", ImGuiSliderFlags_Logarithmic);
            float t = static_cast<float>(s.time);
            if (ImGui::SliderFloat("time", &t, 0.0f, static_cast<float>(sc.animationDuration), "%.3f s")) {
                s.time = t;
                s.timeChanged = true;
            }
        }
    }
    if (ImGui::CollapsingHeader("Camera & view", ImGuiTreeNodeFlags_DefaultOpen)) {
        std::vector<const char*> names;
        for (const auto& n : s.cameraNames) names.push_back(n.c_str());
        if (!names.empty() &&
            ImGui::Combo("camera", &s.cameraIndex, names.data(), static_cast<int>(names.size())))
            s.cameraChanged = true;
        ImGui::Text("position %.2f %.2f %.2f", s.cameraPosition.x, s.cameraPosition.y, s.cameraPosition.z);
        std::vector<const char*> viewNames;
        for (const auto& v : frame::kViews) viewNames.push_back(v.name);
        int current = static_cast<int>(s.view.kind);
        if (ImGui::Combo("view", &current, viewNames.data(), static_cast<int>(viewNames.size())))
            s.view = frame::View{frame::kViews[static_cast<size_t>(current)].kind, -1};
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", s.view.info().help);
        if (ImGui::Button("reload shaders (F5)")) s.reloadRequested = true;
        if (!s.lastShaderMessage.empty()) ImGui::TextWrapped("%s", s.lastShaderMessage.c_str());
    }
    r.drawUi();
    ImGui::End();
}

}  // namespace svogi::app

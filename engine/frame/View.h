#pragma once
// What a frame shows: one table of views (engine/frame/View.cpp). Radiance views follow
// assets/scenes/README.md; data views show G-buffer contents; overlay views draw the octree over the scene.
// Adding a view: an id in shared/interop.h (SVOGI_VIEW_*), a row in kViews, its branch in
// shaders/render/lighting.frag (and in tonemap.frag if it is a data view with its own encoding).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "shared/interop.h"

namespace svogi::frame {

enum class ViewKind : int {
    Final = SVOGI_VIEW_FINAL,
    Albedo = SVOGI_VIEW_ALBEDO,
    Normal = SVOGI_VIEW_NORMAL,
    Depth = SVOGI_VIEW_DEPTH,
    DirectDiffuse = SVOGI_VIEW_DIRECT_DIFFUSE,
    IndirectDiffuse = SVOGI_VIEW_INDIRECT_DIFFUSE,
    IndirectSpecular = SVOGI_VIEW_INDIRECT_SPECULAR,
    Ao = SVOGI_VIEW_AO,
    Voxels = SVOGI_VIEW_VOXELS,        // octree nodes of one level as boxes
    Fragments = SVOGI_VIEW_FRAGMENTS,  // the voxel fragment list as points
};

struct ViewInfo {
    ViewKind kind;
    const char* name;  // on the command line (--view) and in the panel
    bool toneMapped;   // radiance: exposure and the tone curve (else encoded as it is)
    bool overlay;      // drawn by the octree debug pass over the lit scene (needs the octree)
    bool takesLevel;   // "name:K" picks an octree level
    const char* help;
};

inline constexpr std::array<ViewInfo, SVOGI_VIEW_COUNT> kViews = {{
    {ViewKind::Final, "final", true, false, false, "direct + indirect light, tone mapped"},
    {ViewKind::Albedo, "albedo", false, false, false, "the G-buffer's base colour"},
    {ViewKind::Normal, "normal", false, false, false, "the shading normal, n * 0.5 + 0.5"},
    {ViewKind::Depth, "depth", false, false, false, "distance from the eye, s / (s + d)"},
    {ViewKind::DirectDiffuse, "direct-diffuse", true, false, false,
     "direct light as if every surface were Lambertian"},
    {ViewKind::IndirectDiffuse, "indirect-diffuse", true, false, false, "the diffuse cones' light"},
    {ViewKind::IndirectSpecular, "indirect-specular", true, false, false, "the specular cone's light"},
    {ViewKind::Ao, "ao", false, false, false, "ambient occlusion from the diffuse cones"},
    {ViewKind::Voxels, "voxels", false, true, true, "octree nodes of level K (default: the leaves) as boxes"},
    {ViewKind::Fragments, "fragments", false, true, false, "the voxel fragment list as points"},
}};

const ViewInfo& viewInfo(ViewKind kind);

struct View {
    ViewKind kind = ViewKind::Final;
    int voxelLevel = -1;  // for views that take a level: octree level shown (-1: the leaves)
    const ViewInfo& info() const { return viewInfo(kind); }
};

// "final", "albedo", ..., "voxels:K" (K an octree level, 0..kMaxLevels - 1). nullopt for an unknown name.
std::optional<View> parseView(const std::string& name);
std::string viewName(const View& v);
std::vector<std::string> viewNames();  // for --help and the UI (a view that takes a level also takes ":K")

}  // namespace svogi::frame

#pragma once
// What a frame shows. Radiance views follow assets/scenes/README.md; data views show G-buffer contents.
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

struct View {
    ViewKind kind = ViewKind::Final;
    int voxelLevel = -1;  // for ViewKind::Voxels: octree level shown (-1: the leaves)
};

// "final", "albedo", ..., "voxels:K". Returns nullopt for an unknown name.
std::optional<View> parseView(const std::string& name);
std::string viewName(const View& v);
std::vector<std::string> viewNames();  // for --help and the UI ("voxels" takes an optional ":K")

}  // namespace svogi::frame

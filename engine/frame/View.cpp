#include "frame/View.h"

#include <array>
#include <utility>

namespace svogi::frame {

namespace {
constexpr std::array<std::pair<const char*, ViewKind>, 9> kNames = {{
    {"final", ViewKind::Final},
    {"albedo", ViewKind::Albedo},
    {"normal", ViewKind::Normal},
    {"depth", ViewKind::Depth},
    {"direct-diffuse", ViewKind::DirectDiffuse},
    {"indirect-diffuse", ViewKind::IndirectDiffuse},
    {"indirect-specular", ViewKind::IndirectSpecular},
    {"ao", ViewKind::Ao},
    {"fragments", ViewKind::Fragments},
}};
}  // namespace

std::optional<View> parseView(const std::string& name) {
    for (const auto& [n, k] : kNames)
        if (name == n) return View{k, -1};
    if (name.rfind("voxels", 0) == 0) {
        if (name == "voxels") return View{ViewKind::Voxels, -1};
        if (name.size() > 7 && name[6] == ':') {
            try {
                size_t used = 0;
                const int level = std::stoi(name.substr(7), &used);
                if (used == name.size() - 7 && level >= 0 && level <= 12)
                    return View{ViewKind::Voxels, level};
            } catch (...) {
            }
        }
    }
    return std::nullopt;
}

std::string viewName(const View& v) {
    if (v.kind == ViewKind::Voxels)
        return v.voxelLevel < 0 ? "voxels" : "voxels:" + std::to_string(v.voxelLevel);
    for (const auto& [n, k] : kNames)
        if (k == v.kind) return n;
    return "unknown";
}

std::vector<std::string> viewNames() {
    std::vector<std::string> names;
    for (const auto& [n, k] : kNames) names.push_back(n);
    names.push_back("voxels");
    return names;
}

}  // namespace svogi::frame

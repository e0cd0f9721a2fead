#include "frame/View.h"

#include <cassert>

namespace svogi::frame {

static_assert(
    [] {
        for (int i = 0; i < SVOGI_VIEW_COUNT; ++i)
            if (static_cast<int>(kViews[static_cast<std::size_t>(i)].kind) != i) return false;
        return true;
    }(),
    "kViews lists the views in the order of their SVOGI_VIEW_* ids");

const ViewInfo& viewInfo(ViewKind kind) {
    const auto i = static_cast<std::size_t>(kind);
    assert(i < kViews.size());
    return kViews[i];
}

std::optional<View> parseView(const std::string& name) {
    for (const auto& v : kViews) {
        const std::string n = v.name;
        if (name == n) return View{v.kind, -1};
        if (!v.takesLevel || name.size() <= n.size() + 1 || name.compare(0, n.size(), n) != 0 ||
            name[n.size()] != ':')
            continue;
        const std::string digits = name.substr(n.size() + 1);
        if (digits.size() > 2 || digits.find_first_not_of("0123456789") != std::string::npos)
            return std::nullopt;
        const int level = std::stoi(digits);
        if (level >= static_cast<int>(gpu::kMaxLevels)) return std::nullopt;
        return View{v.kind, level};
    }
    return std::nullopt;
}

std::string viewName(const View& v) {
    const ViewInfo& info = v.info();
    return info.takesLevel && v.voxelLevel >= 0 ? std::string(info.name) + ":" + std::to_string(v.voxelLevel)
                                                : info.name;
}

std::vector<std::string> viewNames() {
    std::vector<std::string> names;
    for (const auto& v : kViews) names.push_back(v.name);
    return names;
}

}  // namespace svogi::frame

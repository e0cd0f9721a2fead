#pragma once
// A settings struct's panel section, drawn from its table (settings/Field.h): a checkbox, slider, combo or
// colour editor per field, with the unit in the slider's format and the help as a tooltip.
#include <imgui.h>

#include <cmath>
#include <string>

#include "settings/Field.h"

namespace svogi::ui {

template <class T>
bool drawField(const settings::Field<T>& f, T& s) {
    const settings::Meta& m = f.meta;
    bool changed = false;
    const double value = f.get(s);
    std::string format = m.zeroMeans && value == 0.0 ? std::string(m.zeroMeans) : "";
    switch (f.kind) {
        case settings::Kind::Bool: {
            bool b = value != 0.0;
            if ((changed = ImGui::Checkbox(m.label, &b))) f.set(s, b ? 1.0 : 0.0);
            break;
        }
        case settings::Kind::Choice: {
            const auto names = settings::choiceNames(m);
            int i = static_cast<int>(value);
            if ((changed = ImGui::BeginCombo(m.label, names[static_cast<std::size_t>(i)].c_str()))) {
                changed = false;
                for (int k = 0; k < static_cast<int>(names.size()); ++k)
                    if (ImGui::Selectable(names[static_cast<std::size_t>(k)].c_str(), k == i)) {
                        f.set(s, k);
                        changed = true;
                    }
                ImGui::EndCombo();
            }
            break;
        }
        case settings::Kind::Color:
            changed = ImGui::ColorEdit3(m.label, &f.color(s)->x,
                                        ImGuiColorEditFlags_Float | ImGuiColorEditFlags_HDR);
            break;
        case settings::Kind::Int: {
            int v = static_cast<int>(value);
            if (m.scale == settings::Scale::Pow2) {  // a slider over the exponents
                int e = static_cast<int>(std::lround(std::log2(std::max(v, 1))));
                const int lo = static_cast<int>(std::lround(std::log2(m.min))),
                          hi = static_cast<int>(std::lround(std::log2(m.max)));
                if ((changed = ImGui::SliderInt(m.label, &e, lo, hi, std::to_string(1 << e).c_str())))
                    f.set(s, std::ldexp(1.0, e));
            } else {
                if (format.empty())
                    format = m.scale == settings::Scale::Exponent ? std::to_string(1 << v) + " (2^%d)"
                                                                  : std::string("%d ") + m.unit;
                if ((changed = ImGui::SliderInt(m.label, &v, static_cast<int>(m.min), static_cast<int>(m.max),
                                                format.c_str())))
                    f.set(s, v);
            }
            break;
        }
        case settings::Kind::Float: {
            float v = static_cast<float>(value);
            if (format.empty()) format = std::string(m.max - m.min < 0.1 ? "%.5f " : "%.2f ") + m.unit;
            if ((changed = ImGui::SliderFloat(
                     m.label, &v, static_cast<float>(m.min), static_cast<float>(m.max), format.c_str(),
                     m.scale == settings::Scale::Log ? ImGuiSliderFlags_Logarithmic : 0)))
                f.set(s, v);
            break;
        }
    }
    if (*m.help && ImGui::IsItemHovered())
        ImGui::SetTooltip("%s (%s)", m.help, settings::rangeText(f).c_str());
    return changed;
}

// Every field of the table; returns whether one changed.
template <class T>
bool drawSettings(T& s) {
    bool changed = false;
    settings::forEachField<T>([&](const auto& f) { changed |= drawField(f, s); });
    return changed;
}

}  // namespace svogi::ui

#pragma once
// Command-line options from settings tables (settings/Field.h): every field with a `cli` name becomes
// --NAME, checked against the field's range or choices, its default and range in --help, written straight
// into the settings struct.
#include <CLI/CLI.hpp>

#include <cmath>
#include <string>

#include "settings/Field.h"

namespace svogi::app {

// The value as the command line writes it.
template <class T>
std::string cliValue(const settings::Field<T>& f, double v) {
    switch (f.kind) {
        case settings::Kind::Bool:
            return v != 0.0 ? "on" : "off";
        case settings::Kind::Choice:
            return settings::choiceNames(f.meta)[static_cast<std::size_t>(v)];
        default:
            return settings::numberText(
                f.meta.scale == settings::Scale::Exponent ? std::ldexp(1.0, static_cast<int>(v)) : v);
    }
}

// Parses the command line's text for a field; returns false when it is not an allowed value.
template <class T>
bool parseCliValue(const settings::Field<T>& f, const std::string& text, double& out) {
    if (f.kind == settings::Kind::Bool) {
        if (text != "on" && text != "off") return false;
        out = text == "on" ? 1.0 : 0.0;
        return true;
    }
    if (f.kind == settings::Kind::Choice) {
        const auto names = settings::choiceNames(f.meta);
        for (std::size_t i = 0; i < names.size(); ++i)
            if (names[i] == text) {
                out = static_cast<double>(i);
                return true;
            }
        return false;
    }
    std::size_t used = 0;
    double v = 0.0;
    try {
        v = std::stod(text, &used);
    } catch (const std::exception&) {
        return false;
    }
    if (used != text.size()) return false;
    if (f.meta.scale == settings::Scale::Exponent) {  // given as 2^value
        const double e = std::log2(v);
        if (!(v > 0.0) || e != std::floor(e)) return false;
        v = e;
    }
    out = v;
    return settings::inRange(f, v);
}

// Adds --NAME for each field of `s` that has one, under `group` in --help.
template <class T>
void addSettingsOptions(CLI::App* cmd, T& s, const std::string& group) {
    settings::forEachField<T>([&](const auto& f) {
        if (!f.meta.cli) return;
        const std::string help = std::string(f.meta.help) + " (" + settings::rangeText(f) + ")";
        cmd->add_option_function<std::string>(
               std::string("--") + f.meta.cli,
               [&s, f](const std::string& text) {
                   double v = 0.0;
                   if (!parseCliValue(f, text, v))
                       throw CLI::ValidationError(std::string("--") + f.meta.cli,
                                                  "'" + text + "' is not " + settings::rangeText(f));
                   f.set(s, v);
               },
               help)
            ->type_name(f.kind == settings::Kind::Bool     ? "on|off"
                        : f.kind == settings::Kind::Choice ? f.meta.choices
                                                           : "N")
            ->default_str(cliValue(f, f.get(T{})))
            ->group(group);
    });
}

}  // namespace svogi::app

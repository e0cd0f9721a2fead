#pragma once
// One table per settings struct: each field's default (the member's initializer), range, unit, help, and the
// names it has on the command line, in the panel and in the bench JSON, declared once next to the struct.
// The CLI (app/SettingsCli.h), the panel (ui/SettingsUi.h), the bench JSON and the tests all read the table:
//
//   struct FooSettings {
//       int count = 6;
//       static constexpr auto fields() {
//           return std::tuple{settings::field<&FooSettings::count>(
//               {.key = "count", .label = "count", .help = "how many", .min = 1, .max = 16, .cli =
//               "count"})};
//       }
//   };
#include <glm/glm.hpp>

#include <cmath>
#include <cstdint>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

namespace svogi::settings {

enum class Kind { Bool, Int, Float, Choice, Color };

enum class Scale {
    Linear,
    Log,       // a float slider on a logarithmic scale
    Pow2,      // an int that is a power of two from min to max (a texture size)
    Exponent,  // an int exponent from min to max, shown and given on the command line as 2^value
};

struct Meta {
    const char* key = "";    // JSON key (snake_case)
    const char* label = "";  // panel label
    const char* help = "";   // one line, for --help and the panel's tooltip
    const char* unit = "";   // "deg", "lux", "voxels", ... (empty: none)
    double min = 0.0, max = 1.0;
    const char* cli = nullptr;        // --NAME on the command line (nullptr: the panel only)
    const char* choices = nullptr;    // Kind::Choice: names of the values 0, 1, ... separated by '|'
    const char* zeroMeans = nullptr;  // 0 is a special value ("cube side"), shown as this
    Scale scale = Scale::Linear;
};

// A field of settings struct T: its metadata and how to read and write it through a double (bool 0/1, enums
// by their underlying value) or, for colours, by reference.
template <class T>
struct Field {
    Meta meta;
    Kind kind;
    double (*get)(const T&);
    void (*set)(T&, double);
    glm::vec3* (*color)(T&);  // Kind::Color only
};

namespace detail {
template <class M>
struct MemberOf;
template <class C, class V>
struct MemberOf<V C::*> {
    using Class = C;
    using Value = V;
};
}  // namespace detail

template <auto Member>
constexpr auto field(Meta meta) {
    using T = typename detail::MemberOf<decltype(Member)>::Class;
    using V = typename detail::MemberOf<decltype(Member)>::Value;
    Field<T> f{meta, Kind::Float, nullptr, nullptr, nullptr};
    if constexpr (std::is_same_v<V, glm::vec3>) {
        f.kind = Kind::Color;
        f.color = [](T& t) { return &(t.*Member); };
        f.get = [](const T& t) { return static_cast<double>((t.*Member).x); };
        f.set = [](T&, double) {};
    } else {
        if constexpr (std::is_same_v<V, bool>)
            f.kind = Kind::Bool;
        else if constexpr (std::is_enum_v<V>)
            f.kind = Kind::Choice;
        else if constexpr (std::is_integral_v<V>)
            f.kind = Kind::Int;
        else
            f.kind = Kind::Float;
        f.get = [](const T& t) { return static_cast<double>(t.*Member); };
        f.set = [](T& t, double v) {
            if constexpr (std::is_enum_v<V>)
                t.*Member = static_cast<V>(static_cast<std::underlying_type_t<V>>(v));
            else if constexpr (std::is_same_v<V, bool>)
                t.*Member = v != 0.0;
            else
                t.*Member = static_cast<V>(v);
        };
    }
    return f;
}

// Calls fn(field) for every field of T's table.
template <class T, class Fn>
void forEachField(Fn&& fn) {
    std::apply([&](const auto&... f) { (fn(f), ...); }, T::fields());
}

// The names of a choice field's values ("thin|conservative" -> {"thin", "conservative"}).
inline std::vector<std::string> choiceNames(const Meta& m) {
    std::vector<std::string> names;
    std::string s = m.choices ? m.choices : "";
    for (std::size_t start = 0;;) {
        const std::size_t bar = s.find('|', start);
        names.push_back(s.substr(start, bar - start));
        if (bar == std::string::npos) break;
        start = bar + 1;
    }
    return names;
}

// A number for people: 0.5, 16, 0.0002 (no trailing zeros).
inline std::string numberText(double v) {
    std::string s = std::to_string(v);
    s.erase(s.find_last_not_of('0') + 1);
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s;
}

// Whether v is an allowed value of the field (in range, a power of two where it must be one, a choice).
template <class T>
bool inRange(const Field<T>& f, double v) {
    if (!std::isfinite(v)) return false;
    switch (f.kind) {
        case Kind::Bool:
            return v == 0.0 || v == 1.0;
        case Kind::Choice:
            return v >= 0.0 && v < static_cast<double>(choiceNames(f.meta).size()) && v == std::floor(v);
        case Kind::Color:
            return true;
        case Kind::Int:
            if (v != std::floor(v)) return false;
            if (f.meta.scale == Scale::Pow2 &&
                (static_cast<std::int64_t>(v) & (static_cast<std::int64_t>(v) - 1)) != 0)
                return false;
            [[fallthrough]];
        case Kind::Float:
            return (v >= f.meta.min && v <= f.meta.max) || (f.meta.zeroMeans && v == 0.0);
    }
    return false;
}

// The range for people: "1..16", "10..120 deg", "32..2048 (a power of two)", with the special zero.
template <class T>
std::string rangeText(const Field<T>& f) {
    if (f.kind == Kind::Bool) return "on|off";
    if (f.kind == Kind::Choice) return f.meta.choices;
    if (f.kind == Kind::Color) return "linear RGB";
    const bool exponent = f.meta.scale == Scale::Exponent;
    std::string r = numberText(exponent ? std::ldexp(1.0, static_cast<int>(f.meta.min)) : f.meta.min) + ".." +
                    numberText(exponent ? std::ldexp(1.0, static_cast<int>(f.meta.max)) : f.meta.max);
    if (*f.meta.unit) r += std::string(" ") + f.meta.unit;
    if (f.meta.scale == Scale::Pow2 || exponent) r += ", a power of two";
    if (f.meta.zeroMeans) r += std::string("; 0: ") + f.meta.zeroMeans;
    return r;
}

}  // namespace svogi::settings

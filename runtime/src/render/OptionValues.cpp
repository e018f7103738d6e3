// SPDX-License-Identifier: MIT
#include "render/OptionValues.h"

#include <loamap/Names.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace loamap::keys {

namespace {

using nlohmann::json;
using nlohmann::ordered_json;

// ---- reading ----------------------------------------------------------------------------

// A value that does not fit its key: the reason, or "" when it fits.
using Why = std::string;

std::string shown(const json &j) {
    std::string s = j.dump();
    return s.size() > 40 ? s.substr(0, 37) + "..." : s;
}

Why number(const json &j, double &out) {
    if (!j.is_number()) return "expected a number, got " + shown(j);
    out = j.get<double>();
    return {};
}

Why number(const json &j, float &out) {
    double d = 0.0;
    if (Why w = number(j, d); !w.empty()) return w;
    if (!(std::abs(d) <= double(std::numeric_limits<float>::max())))
        return "number " + shown(j) + " is out of range";
    out = float(d);
    return {};
}

template <typename I> Why integer(const json &j, I &out) {
    if (!j.is_number_integer()) return "expected an integer, got " + shown(j);
    const bool negative = !j.is_number_unsigned() && j.get<std::int64_t>() < 0;
    if (negative ? std::numeric_limits<I>::min() == 0 ||
                       j.get<std::int64_t>() < std::int64_t(std::numeric_limits<I>::min())
                 : j.get<std::uint64_t>() > std::uint64_t(std::numeric_limits<I>::max()))
        return "integer " + shown(j) + " is out of range";
    out = negative ? I(j.get<std::int64_t>()) : I(j.get<std::uint64_t>());
    return {};
}

// "#rrggbb", "#rrggbbaa" (alpha allowed) or [r, g, b(, a)] in 0..1; alpha defaults to 1.
Why colour(const json &j, float *out, bool alpha) {
    const char *kinds = alpha ? "a colour (\"#rrggbb\", \"#rrggbbaa\" or [r, g, b(, a)] in 0..1)"
                              : "a colour (\"#rrggbb\" or [r, g, b] in 0..1)";
    if (j.is_string()) {
        const std::string s = j.get<std::string>();
        const bool hex = std::all_of(s.begin() + std::min<std::size_t>(1, s.size()), s.end(),
                                     [](char c) { return std::isxdigit((unsigned char)c); });
        if (s.empty() || s[0] != '#' || !hex || !(s.size() == 7 || (alpha && s.size() == 9)))
            return std::string("expected ") + kinds + ", got " + shown(j);
        for (std::size_t i = 0; i < 4; ++i) {
            if (i == 3 && s.size() == 7) {
                if (alpha) out[3] = 1.0f;
                break;
            }
            out[i] = float(std::stoi(s.substr(1 + 2 * i, 2), nullptr, 16)) / 255.0f;
        }
        return {};
    }
    if (!j.is_array() || !(j.size() == 3 || (alpha && j.size() == 4)))
        return std::string("expected ") + kinds + ", got " + shown(j);
    for (std::size_t i = 0; i < j.size(); ++i) {
        if (!j[i].is_number()) return std::string("expected ") + kinds + ", got " + shown(j);
        const double c = j[i].get<double>();
        if (!(c >= 0.0 && c <= 1.0))
            return "colour component " + std::to_string(i) + " is " + shown(j[i]) +
                   ", outside 0..1";
        out[i] = float(c);
    }
    if (alpha && j.size() == 3) out[3] = 1.0f;
    return {};
}

template <typename V> Why vector(const json &j, V &out) {
    if (!j.is_array() || j.size() != std::size_t(V::length()))
        return "expected " + std::to_string(V::length()) + " numbers, got " + shown(j);
    for (int i = 0; i < V::length(); ++i)
        if (Why w = number(j[std::size_t(i)], out[i]); !w.empty()) return w;
    return {};
}

template <typename E> Why enumName(const json &j, E &out) {
    const auto e = j.is_string() ? parseName<E>(j.get<std::string>()) : std::nullopt;
    if (!e) return "expected " + nameList<E>() + ", got " + shown(j);
    out = *e;
    return {};
}

Why ranges(const json &j, std::vector<std::array<float, 4>> &out) {
    if (!j.is_array()) return "expected [[d_start, d_full_start, d_full_end, d_end], ...]";
    out.assign(j.size(), {});
    for (std::size_t i = 0; i < j.size(); ++i) {
        if (!j[i].is_array() || j[i].size() != 4)
            return "range " + std::to_string(i) + ": expected 4 distances, got " + shown(j[i]);
        for (std::size_t c = 0; c < 4; ++c)
            if (Why w = number(j[i][c], out[i][c]); !w.empty())
                return "range " + std::to_string(i) + ": " + w;
    }
    return {};
}

template <typename T> Why optionalNumber(const json &j, std::optional<T> &out) {
    if (j.is_null()) return out.reset(), Why{};
    T v{};
    if (Why w = number(j, v); !w.empty()) return w + " or null";
    out = v;
    return {};
}

Why overrides(const json &j, std::vector<LandmarkOverride> &out) {
    if (!j.is_array()) return "expected a list of {\"landmark\": index, ...}, got " + shown(j);
    out.assign(j.size(), {});
    for (std::size_t i = 0; i < j.size(); ++i) {
        const std::string at = "entry " + std::to_string(i) + ": ";
        if (!j[i].is_object() || !j[i].contains("landmark"))
            return at + "expected {\"landmark\": index, ...}, got " + shown(j[i]);
        LandmarkOverride &o = out[i];
        for (const auto &[name, v] : j[i].items()) {
            Why w;
            if (name == "landmark")
                w = integer(v, o.landmark);
            else if (name == "enabled")
                w = v.is_boolean() ? (o.enabled = v.get<bool>(), Why{}) : "expected true or false";
            else if (name == "weight")
                w = optionalNumber(v, o.weight);
            else if (name == "d_start_m")
                w = optionalNumber(v, o.dStartM);
            else if (name == "d_end_m")
                w = optionalNumber(v, o.dEndM);
            else
                w = "unknown key '" + name + "' (landmark, enabled, weight, d_start_m, d_end_m)";
            if (!w.empty()) return at + name + ": " + w;
        }
    }
    return {};
}

struct Reader {
    const json &j;
    Why operator()(bool *f) const {
        if (!j.is_boolean()) return "expected true or false, got " + shown(j);
        *f = j.get<bool>();
        return {};
    }
    Why operator()(int *f) const { return integer(j, *f); }
    Why operator()(std::size_t *f) const { return integer(j, *f); }
    Why operator()(std::uint32_t *f) const { return integer(j, *f); }
    Why operator()(float *f) const { return number(j, *f); }
    Why operator()(double *f) const { return number(j, *f); }
    Why operator()(Rgba f) const { return colour(j, &f.v->x, true); }
    Why operator()(Rgb f) const { return colour(j, &f.v->x, false); }
    Why operator()(Direction f) const {
        glm::vec3 v;
        if (Why w = vector(j, v); !w.empty()) return w;
        if (glm::length(v) == 0.0f) return "the direction must not be zero";
        *f.v = v;
        return {};
    }
    Why operator()(Ramp f) const {
        if (!j.is_array() || j.size() != f.v->size())
            return "expected " + std::to_string(f.v->size()) + " colours, got " + shown(j);
        for (std::size_t i = 0; i < f.v->size(); ++i)
            if (Why w = colour(j[i], &(*f.v)[i].x, false); !w.empty())
                return "colour " + std::to_string(i) + ": " + w;
        return {};
    }
    Why operator()(Cap f) const {
        if (j.is_null()) return *f.v = std::numeric_limits<float>::infinity(), Why{};
        Why w = number(j, *f.v);
        return w.empty() ? w : w + " or null";
    }
    Why operator()(std::optional<float> *f) const { return optionalNumber(j, *f); }
    Why operator()(std::optional<double> *f) const { return optionalNumber(j, *f); }
    Why operator()(std::optional<glm::dvec3> *f) const {
        if (j.is_null()) return f->reset(), Why{};
        glm::dvec3 v;
        if (Why w = vector(j, v); !w.empty()) return w + " or null";
        *f = v;
        return {};
    }
    Why operator()(glm::dvec2 *f) const { return vector(j, *f); }
    Why operator()(std::vector<std::array<float, 4>> *f) const { return ranges(j, *f); }
    Why operator()(std::vector<LandmarkOverride> *f) const { return overrides(j, *f); }
    template <typename E> Why operator()(E *f) const { return enumName(j, *f); }
};

// ---- writing ----------------------------------------------------------------------------

// The shortest decimal that reads back as `f`: 0.62f is written 0.62, not 0.6200000047.
// The fewest significant digits that read back as the same float (at most 9 always do);
// printf and strtof, which every C library has (floating-point to_chars is not in all).
double tidy(float f) {
    if (!std::isfinite(f)) return double(f);
    char buf[32];
    for (int digits = 1; digits <= 9; ++digits) {
        std::snprintf(buf, sizeof buf, "%.*g", digits, double(f));
        if (std::strtof(buf, nullptr) == f) break;
    }
    return std::strtod(buf, nullptr);
}

ordered_json floats(const float *v, int n) {
    ordered_json a = ordered_json::array();
    for (int i = 0; i < n; ++i)
        a.push_back(tidy(v[i]));
    return a;
}

struct Writer {
    ordered_json operator()(bool *f) const { return *f; }
    ordered_json operator()(int *f) const { return *f; }
    ordered_json operator()(std::size_t *f) const { return *f; }
    ordered_json operator()(std::uint32_t *f) const { return *f; }
    ordered_json operator()(float *f) const { return tidy(*f); }
    ordered_json operator()(double *f) const { return *f; }
    ordered_json operator()(Rgba f) const { return floats(&f.v->x, 4); }
    ordered_json operator()(Rgb f) const { return floats(&f.v->x, 3); }
    ordered_json operator()(Direction f) const { return floats(&f.v->x, 3); }
    ordered_json operator()(Ramp f) const {
        ordered_json a = ordered_json::array();
        for (const glm::vec3 &c : *f.v)
            a.push_back(floats(&c.x, 3));
        return a;
    }
    ordered_json operator()(Cap f) const {
        return std::isfinite(*f.v) ? ordered_json(tidy(*f.v)) : ordered_json(nullptr);
    }
    ordered_json operator()(std::optional<float> *f) const {
        return *f ? ordered_json(tidy(**f)) : ordered_json(nullptr);
    }
    ordered_json operator()(std::optional<double> *f) const {
        return *f ? ordered_json(**f) : ordered_json(nullptr);
    }
    ordered_json operator()(std::optional<glm::dvec3> *f) const {
        return *f ? ordered_json{(*f)->x, (*f)->y, (*f)->z} : ordered_json(nullptr);
    }
    ordered_json operator()(glm::dvec2 *f) const { return ordered_json{f->x, f->y}; }
    ordered_json operator()(std::vector<std::array<float, 4>> *f) const {
        ordered_json a = ordered_json::array();
        for (const auto &r : *f)
            a.push_back(floats(r.data(), 4));
        return a;
    }
    ordered_json operator()(std::vector<LandmarkOverride> *f) const {
        ordered_json a = ordered_json::array();
        for (const LandmarkOverride &o : *f) {
            ordered_json e{{"landmark", o.landmark}, {"enabled", o.enabled}};
            if (o.weight) e["weight"] = tidy(*o.weight);
            if (o.dStartM) e["d_start_m"] = tidy(*o.dStartM);
            if (o.dEndM) e["d_end_m"] = tidy(*o.dEndM);
            a.push_back(std::move(e));
        }
        return a;
    }
    template <typename E> ordered_json operator()(E *f) const { return nameOf(*f); }
};

// What a key's value is, for docs/style.md.
struct TypeName {
    std::string operator()(bool *) const { return "true or false"; }
    std::string operator()(int *) const { return "integer"; }
    std::string operator()(std::size_t *) const { return "integer (bytes)"; }
    std::string operator()(std::uint32_t *) const { return "integer"; }
    std::string operator()(float *) const { return "number"; }
    std::string operator()(double *) const { return "number"; }
    std::string operator()(Rgba) const { return "colour"; }
    std::string operator()(Rgb) const { return "colour (no alpha)"; }
    std::string operator()(Direction) const { return "[x, y, z]"; }
    std::string operator()(Ramp f) const {
        return std::to_string(f.v->size()) + " colours (no alpha)";
    }
    std::string operator()(Cap) const { return "number or null"; }
    std::string operator()(std::optional<float> *) const { return "number or null"; }
    std::string operator()(std::optional<double> *) const { return "number or null"; }
    std::string operator()(std::optional<glm::dvec3> *) const { return "[x, y, z] or null"; }
    std::string operator()(glm::dvec2 *) const { return "[x, y]"; }
    std::string operator()(std::vector<std::array<float, 4>> *) const {
        return "list of [4 numbers]";
    }
    std::string operator()(std::vector<LandmarkOverride> *) const { return "list of objects"; }
    template <typename E> std::string operator()(E *) const { return nameList<E>(); }
};

} // namespace

std::string readValue(const nlohmann::json &j, Field field) { return std::visit(Reader{j}, field); }

nlohmann::ordered_json writeValue(Field field) { return std::visit(Writer{}, field); }

std::string typeName(Field field) { return std::visit(TypeName{}, field); }

} // namespace loamap::keys

// SPDX-License-Identifier: MIT
// Options and style documents (loamap/StyleJson.h): every value is read and written through
// the type of its field in the key table (render/OptionKeys.cpp), so a key is declared once.
#include "render/OptionValues.h"

#include <loamap/Check.h>
#include <loamap/Names.h>

#include <algorithm>
#include <nlohmann/json.hpp>

namespace loamap {

namespace {

using nlohmann::json;
using nlohmann::ordered_json;

// ---- documents --------------------------------------------------------------------------

Error invalid(std::string what) { return Error{ErrorCode::InvalidArgument, std::move(what), {}}; }

// The closest of `names` to `name` (at most two edits away), for "did you mean".
std::string_view nearest(std::string_view name, const std::vector<std::string_view> &names) {
    std::string_view best;
    std::size_t bestD = 3;
    for (std::string_view n : names) {
        std::vector<std::size_t> row(n.size() + 1);
        for (std::size_t j = 0; j <= n.size(); ++j)
            row[j] = j;
        for (std::size_t i = 1; i <= name.size(); ++i) {
            std::size_t diag = row[0]++;
            for (std::size_t j = 1; j <= n.size(); ++j) {
                const std::size_t up = row[j];
                row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (name[i - 1] != n[j - 1])});
                diag = up;
            }
        }
        if (row[n.size()] < bestD) bestD = row[n.size()], best = n;
    }
    return best;
}

// Applies the members of object `j` found at `prefix` ("" or "style.kinds.") onto `o`.
Result<void> applyObject(const json &j, const std::string &prefix, MapOptions &o, bool styleOnly) {
    std::vector<std::string_view> here; // the names a member at this level may have
    for (const keys::Entry &e : keys::entries())
        if (e.key.starts_with(prefix)) {
            std::string_view rest = e.key.substr(prefix.size());
            rest = rest.substr(0, rest.find('.'));
            if (std::find(here.begin(), here.end(), rest) == here.end()) here.push_back(rest);
        }
    for (const auto &[name, value] : j.items()) {
        const std::string key = prefix + name;
        const auto &all = keys::entries();
        const auto e = std::find_if(all.begin(), all.end(), [&](const keys::Entry &x) {
            return x.key == key && (!styleOnly || x.style);
        });
        if (e != all.end()) {
            if (const std::string w = keys::readValue(value, e->field(o)); !w.empty())
                return tl::unexpected(invalid("'" + key + "': " + w));
            continue;
        }
        const bool group = std::any_of(all.begin(), all.end(), [&](const keys::Entry &x) {
            return x.key.starts_with(key + ".") && (!styleOnly || x.style);
        });
        if (group && value.is_object()) {
            if (auto ok = applyObject(value, key + ".", o, styleOnly); !ok) return ok;
            continue;
        }
        if (group) return tl::unexpected(invalid("'" + key + "': expected an object of keys"));
        const bool option = std::any_of(all.begin(), all.end(), [&](const keys::Entry &x) {
            return x.key == key || x.key.starts_with(key + ".");
        });
        if (option) // a key of the options document, but not of a style
            return tl::unexpected(
                invalid("'" + key + "' is not a style key (set it with the options)"));
        std::string why = "unknown key '" + name + "'";
        if (!prefix.empty()) why += " in '" + prefix.substr(0, prefix.size() - 1) + "'";
        if (const std::string_view n = nearest(name, here); !n.empty())
            why += " (did you mean '" + std::string(n) + "'?)";
        return tl::unexpected(invalid(why));
    }
    return {};
}

Result<void> apply(std::string_view text, MapOptions &options, bool styleOnly) {
    const char *what = styleOnly ? "style: " : "options: ";
    json j = json::parse(text.begin(), text.end(), nullptr, false);
    if (j.is_discarded()) return fail(ErrorCode::InvalidArgument, std::string(what) + "not JSON");
    if (!j.is_object())
        return fail(ErrorCode::InvalidArgument, std::string(what) + "expected a JSON object");
    MapOptions copy = options; // a refused document leaves the options as they were
    if (auto ok = applyObject(j, "", copy, styleOnly); !ok)
        return fail(ErrorCode::InvalidArgument, what + ok.error().message);
    options = std::move(copy);
    return {};
}

std::string write(const MapOptions &options, bool styleOnly) {
    MapOptions o = options; // the table's fields point into a mutable MapOptions
    ordered_json doc = ordered_json::object();
    for (const keys::Entry &e : keys::entries()) {
        if (styleOnly && !e.style) continue;
        ordered_json *at = &doc;
        std::string_view rest = e.key;
        for (std::size_t dot; (dot = rest.find('.')) != std::string_view::npos;) {
            at = &(*at)[std::string(rest.substr(0, dot))];
            rest = rest.substr(dot + 1);
        }
        (*at)[std::string(rest)] = keys::writeValue(e.field(o));
    }
    return doc.dump(2) + "\n";
}

// The night style: what differs from the day (the defaults). Hex colours are 8-bit sRGB.
constexpr std::string_view kNight = R"({
  "style": {
    "kinds": {"building": "#3a3f4c", "block": "#343846", "landmark": "#d67854",
              "road": "#464a56", "water": "#142848", "green": "#22382c", "wood": "#1c3024",
              "terrain": "#3c3a34", "ground": "#1e2026"},
    "roads": {"minor": "#40444e", "residential": "#484c58", "tertiary": "#525560",
              "secondary": "#5e5a52", "primary": "#6a5e46", "motorway": "#7a5c3e",
              "rail": "#5a5a64", "waterway": "#1e345a", "coastline": "#142848"},
    "road_outline_shade": 1.8,
    "height_low": "#3a3e48", "height_high": "#6e6458",
    "terrain_ramp": ["#1c2a1e", "#2c3420", "#3e3a28", "#3a2e22", "#322c28", "#6a6a70"],
    "ambient": 0.3,
    "clear_colour": "#0c0e14", "sky_horizon": "#1a2030", "sky_zenith": "#04060e"
  },
  "labels": {"fill": "#ecece0", "halo": "#0a0c12e6", "poi_fill": "#d8d4c4",
             "poi_halo": "#0a0c12e6"},
  "route": {"colour": "#5aa6ff"}
})";

} // namespace

std::span<const OptionKey> optionKeys() {
    // The type names live as long as the table that points at them.
    static const std::vector<std::string> types = [] {
        std::vector<std::string> out;
        MapOptions o;
        for (const keys::Entry &e : keys::entries())
            out.push_back(keys::typeName(e.field(o)));
        return out;
    }();
    static const std::vector<OptionKey> table = [] {
        std::vector<OptionKey> out;
        for (std::size_t i = 0; i < keys::entries().size(); ++i) {
            const keys::Entry &e = keys::entries()[i];
            out.push_back({e.key, types[i], e.doc, e.sample, e.style});
        }
        std::stable_partition(out.begin(), out.end(), [](const OptionKey &k) { return k.style; });
        return out;
    }();
    return table;
}

Result<void> applyOptionsJson(std::string_view json, MapOptions &options) {
    return apply(json, options, false);
}

std::string optionsJson(const MapOptions &options) { return write(options, false); }

Result<void> applyStyleJson(std::string_view json, MapOptions &options) {
    return apply(json, options, true);
}

std::string styleJson(const MapOptions &options) { return write(options, true); }

std::optional<std::string> builtinStyle(std::string_view name) {
    if (name == "day") return styleJson(MapOptions{});
    if (name != "night") return std::nullopt;
    MapOptions night;
    auto ok = applyStyleJson(kNight, night);
    LOAMAP_CHECK(ok.has_value(), "the built-in night style must apply");
    return styleJson(night);
}

} // namespace loamap

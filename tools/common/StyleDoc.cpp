// SPDX-License-Identifier: MIT
#include "StyleDoc.h"

#include <loamap/StyleJson.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace loamap::tools {

namespace {

using nlohmann::json;

constexpr const char *kIntro = R"(# Style and options documents

<!-- Made by `loamap-render --style-doc` from the key table (runtime/src/render/OptionKeys.cpp):
     run tools/gen-cli-doc.sh after changing it; ctest style_doc_matches_keys checks. -->

Every option of a renderer (`MapOptions`, `loamap/MapOptions.h`) has a key in one JSON
document. A *style* is the part of it that sets the look: the colours of each feature kind and
road class, the roads' minimum width on screen, light, fog, sky, the clear colour, the terrain
style and ramp, label and point-of-interest sizes and colours, the route's colour and width.

| where | sets |
|---|---|
| `loamap-render --style FILE\|day\|night`, `loamap-view --style FILE\|day\|night` | a style (the other view options apply over it) |
| C++ `applyStyleJson(json, options)`, `styleJson(options)`, `builtinStyle(name)` (`loamap/StyleJson.h`) | a style onto a `MapOptions` |
| C++ `applyOptionsJson(json, options)`, `optionsJson(options)` | any option |
| C `loamap_set_style_json(r, json_or_name, err, err_len)` | a style, or `"day"` / `"night"` |
| C `loamap_set_options_json(r, json, err, err_len)`, `loamap_get_options_json(r, buf, capacity, &needed)` | any option; the current options ([embedding.md](embedding.md#options-as-json)) |

**The document.** A JSON object; objects nest along a key's dots, so `style.kinds.water` is
`{"style": {"kinds": {"water": "#142848"}}}`; a dotted key may also stand flat
(`{"style.kinds.water": "#142848"}`). A document names only the keys it changes: the others
keep their values. Enums are names (`"birdseye"`). Optional values take `null` for unset.

**Colours** are `"#rrggbb"`, `"#rrggbbaa"` (8-bit, alpha 255 when left out) or arrays of
components in 0..1, `[r, g, b]` or `[r, g, b, a]` (alpha 1 when left out); colours marked "no
alpha" take `"#rrggbb"` or `[r, g, b]`. The writer gives arrays, with the shortest decimals that
read back the same float, so a written document applies back to the same options (this page
shows colours of 8-bit components in hex).

**Errors.** A document that is not JSON, names an unknown key (`unknown key 'watr' in
'style.kinds' (did you mean 'water'?)`), gives a value of the wrong type (`'style.kinds.water':
expected a colour ..., got 3`), a colour component outside 0..1, or, for a style, a key that is
not a style key, is refused with a message naming the key; so is a value the renderer's checks
refuse (`label options: size 4..128 px, ...`). A refused document changes nothing: it is
applied to a copy.

**Built-in styles.** `day` is the defaults below; `night` (dark ground and blocks, dark blue
water, dim roads with light outlines, light labels with a dark halo, a dark sky) sets the keys
listed at the end of this page and the rest as `day`. Both set every style key, so either
replaces the whole look.

)";

std::string cell(std::string s) {
    std::string out;
    for (char c : s)
        out += c == '|' ? std::string("\\|") : std::string(1, c);
    return out;
}

json::json_pointer pointerOf(std::string_view key) {
    json::json_pointer p;
    for (std::size_t d; (d = key.find('.')) != std::string_view::npos; key.remove_prefix(d + 1))
        p /= std::string(key.substr(0, d));
    return p / std::string(key);
}

// A colour of 8-bit components as "#rrggbb(aa)" (how a style file would write it); other values as
// JSON.
std::string shown(const json &v) {
    if (v.is_array() && !v.empty() && v[0].is_array()) {
        std::string out = "[";
        for (const json &c : v)
            out += (out.size() > 1 ? ", " : "") + shown(c);
        return out + "]";
    }
    if (!v.is_array() || v.size() < 3 || v.size() > 4) return v.dump();
    std::string hex = "\"#";
    for (std::size_t i = 0; i < v.size(); ++i) {
        const double c = v[i].get<double>() * 255.0;
        if (std::abs(c - std::round(c)) > 1e-3) return v.dump();
        if (i == 3 && std::round(c) == 255.0) break;
        char buf[3];
        std::snprintf(buf, sizeof buf, "%02x", int(std::round(c)));
        hex += buf;
    }
    return hex + "\"";
}

std::string table(bool style, const json &defaults) {
    std::string out = "| key | type | default | what it does |\n|---|---|---|---|\n";
    for (const OptionKey &k : optionKeys())
        if (k.style == style)
            out += "| `" + std::string(k.key) + "` | " + cell(std::string(k.type)) + " | `" +
                   cell(shown(defaults.at(pointerOf(k.key)))) + "` | " + cell(std::string(k.doc)) +
                   " |\n";
    return out;
}

} // namespace

std::string styleMarkdown() {
    const json defaults = json::parse(optionsJson(MapOptions{}));
    std::string out = kIntro;
    out += "## Style keys\n\n" + table(true, defaults);
    out += "\n## The other option keys\n\nNot part of a style: set them with the options "
           "document.\n\n" +
           table(false, defaults);
    out += "\n## What `night` changes\n\n| key | night |\n|---|---|\n";
    const json night = json::parse(*builtinStyle("night"));
    for (const OptionKey &k : optionKeys())
        if (k.style && night.at(pointerOf(k.key)) != defaults.at(pointerOf(k.key)))
            out += "| `" + std::string(k.key) + "` | `" + cell(shown(night.at(pointerOf(k.key)))) +
                   "` |\n";
    return out;
}

} // namespace loamap::tools

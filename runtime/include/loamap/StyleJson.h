// SPDX-License-Identifier: MIT
// MapOptions as JSON: one key table (docs/style.md lists it) drives the parser, the writer and
// the documentation. A style document is the part of it that sets the look: colours, light,
// fog, sky, road and label sizes, the terrain style (the keys marked `style`).
#pragma once

#include <loamap/MapOptions.h>
#include <loamap/Result.h>

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace loamap {

/** One key of the options document, as docs/style.md shows it. */
struct OptionKey {
    std::string_view key;    ///< dotted path of nested objects: "style.kinds.water"
    std::string_view type;   ///< what the value is: "colour", "number", "one of: a, b", ...
    std::string_view doc;    ///< what it does
    std::string_view sample; ///< a valid value other than the default, as JSON (tests, docs)
    bool style = false;      ///< part of a style document
};

/** Every key, in the order of docs/style.md (style keys first). */
std::span<const OptionKey> optionKeys();

/** Applies the keys `json` holds onto `options`; keys it does not name keep their values.
 *  Objects nest along the dotted key ({"style": {"kinds": {"water": ...}}}). Colours are
 *  "#rrggbb", "#rrggbbaa" or [r, g, b] / [r, g, b, a] with components in 0..1; optional values
 *  take null for "unset". Fails with InvalidArgument naming the key and the problem (not JSON,
 *  unknown key, wrong type, colour out of range); `options` is then unchanged. Checks each
 *  value's type and colour ranges only: MapRenderer::setOptions checks the rest. */
Result<void> applyOptionsJson(std::string_view json, MapOptions &options);

/** Every key of `options` as one JSON document (applyOptionsJson of it gives `options`). */
std::string optionsJson(const MapOptions &options);

/** applyOptionsJson for a style document: a key outside the style is refused too. */
Result<void> applyStyleJson(std::string_view json, MapOptions &options);

/** The style keys of `options` as a style document. */
std::string styleJson(const MapOptions &options);

/** A built-in style document: "day" (the defaults of MapOptions) or "night" (dark ground and
 *  blocks, dark blue water, dim roads with light outlines, light labels with a dark halo, a
 *  dark sky); nothing for another name. Every style key is set, so applying one replaces the
 *  whole look. */
std::optional<std::string> builtinStyle(std::string_view name);

} // namespace loamap

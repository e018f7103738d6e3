// SPDX-License-Identifier: MIT
// The key table behind loamap/StyleJson.h: each key points at its field of MapOptions; the
// field's C++ type says how the value is read, written and described (render/StyleJson.cpp).
#pragma once

#include <loamap/StyleJson.h>

#include <span>
#include <variant>

namespace loamap::keys {

struct Rgba {
    glm::vec4 *v;
};
struct Rgb {
    glm::vec3 *v;
};
struct Direction { // a vector that must not be zero
    glm::vec3 *v;
};
struct Ramp {
    std::array<glm::vec3, 6> *v;
};
struct Cap { // null: none (infinity)
    float *v;
};

using Field =
    std::variant<bool *, int *, float *, double *, std::size_t *, std::uint32_t *, Rgba, Rgb,
                 Direction, Ramp, Cap, std::optional<float> *, std::optional<double> *,
                 std::optional<glm::dvec3> *, glm::dvec2 *, std::vector<std::array<float, 4>> *,
                 std::vector<LandmarkOverride> *, TransitionMode *, ViewMode *, TerrainMode *,
                 TerrainStyle *, GammaMode *, LodReference *, LensCut *, DepthCues *>;

struct Entry {
    std::string_view key;
    Field (*field)(MapOptions &);
    std::string_view doc;
    std::string_view sample; ///< valid, not the default (JSON)
    bool style;
};

/** The table, in documentation order. */
std::span<const Entry> entries();

} // namespace loamap::keys

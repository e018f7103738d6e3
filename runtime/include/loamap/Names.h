// SPDX-License-Identifier: MIT
// Enum <-> name tables for the options, shared by the CLI (tools/common/ViewArgs.cpp), the C
// API and the docs, so a mode is spelled once.
#pragma once

#include <loamap/MapOptions.h>
#include <loamap/pack/Manifest.h>

#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace loamap {

template <typename E> struct NameTable;

template <> struct NameTable<TransitionMode> {
    static constexpr std::pair<TransitionMode, std::string_view> kNames[] = {
        {TransitionMode::Alpha, "alpha"}, {TransitionMode::Vertical, "vertical"}};
};
template <> struct NameTable<ViewMode> {
    static constexpr std::pair<ViewMode, std::string_view> kNames[] = {
        {ViewMode::Perspective, "perspective"},
        {ViewMode::BirdsEye, "birdseye"},
        {ViewMode::Pedestrian, "pedestrian"}};
};
template <> struct NameTable<TerrainMode> {
    static constexpr std::pair<TerrainMode, std::string_view> kNames[] = {
        {TerrainMode::Smooth, "smooth"}, {TerrainMode::Stepped, "stepped"}};
};
template <> struct NameTable<TerrainStyle> {
    static constexpr std::pair<TerrainStyle, std::string_view> kNames[] = {
        {TerrainStyle::Shaded, "shaded"},
        {TerrainStyle::Hypsometric, "hypsometric"},
        {TerrainStyle::Tinted, "tinted"},
        {TerrainStyle::Tanaka, "tanaka"}};
};
template <> struct NameTable<GammaMode> {
    static constexpr std::pair<GammaMode, std::string_view> kNames[] = {
        {GammaMode::Global, "global"},
        {GammaMode::Distance, "distance"},
        {GammaMode::Lens, "lens"}};
};

template <> struct NameTable<LodReference> {
    static constexpr std::pair<LodReference, std::string_view> kNames[] = {
        {LodReference::Eye, "eye"}, {LodReference::Focus, "focus"}};
};
template <> struct NameTable<LensCut> {
    static constexpr std::pair<LensCut, std::string_view> kNames[] = {
        {LensCut::Feature, "feature"}, {LensCut::Fragment, "fragment"}};
};

template <> struct NameTable<DepthCues> {
    static constexpr std::pair<DepthCues, std::string_view> kNames[] = {
        {DepthCues::Off, "off"}, {DepthCues::Contact, "contact"}, {DepthCues::Shadows, "shadows"}};
};

template <> struct NameTable<pack::LabelKind> {
    static constexpr std::pair<pack::LabelKind, std::string_view> kNames[] = {
        {pack::LabelKind::Road, "road"},       {pack::LabelKind::Landmark, "landmark"},
        {pack::LabelKind::Place, "place"},     {pack::LabelKind::Water, "water"},
        {pack::LabelKind::Contour, "contour"}, {pack::LabelKind::Poi, "poi"},
        {pack::LabelKind::Charset, "charset"}};
};

/** A feature's kind as loamap-inspect and loamap-view print it ("building", "road", ...). */
inline std::string_view featureKindName(const pack::Feature &f) {
    switch (f.kind) {
    case pack::FeatureKind::Building:
        return "building";
    case pack::FeatureKind::Block:
        return "block";
    case pack::FeatureKind::Landmark:
        return "landmark";
    case pack::FeatureKind::Road:
        return f.styleClass >= pack::kRoadOutlineStyle ? "road_outline" : "road";
    case pack::FeatureKind::Water:
        return "water";
    case pack::FeatureKind::Green:
        return "area";
    case pack::FeatureKind::Wood:
        return "wood";
    case pack::FeatureKind::Terrain:
        return "terrain";
    case pack::FeatureKind::Ground:
        return "ground";
    }
    return "unknown";
}

/** The name of `value` ("" for a value outside the table). */
template <typename E> constexpr std::string_view nameOf(E value) {
    for (const auto &[e, name] : NameTable<E>::kNames)
        if (e == value) return name;
    return {};
}

/** The value named `name`, or nothing. */
template <typename E> constexpr std::optional<E> parseName(std::string_view name) {
    for (const auto &[e, n] : NameTable<E>::kNames)
        if (n == name) return e;
    return std::nullopt;
}

/** "a, b or c": the names, for messages and docs. */
template <typename E> std::string nameList() {
    std::string out;
    const std::size_t n = std::size(NameTable<E>::kNames);
    for (std::size_t i = 0; i < n; ++i) {
        if (i > 0) out += i + 1 == n ? " or " : ", ";
        out += NameTable<E>::kNames[i].second;
    }
    return out;
}

} // namespace loamap

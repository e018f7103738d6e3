// SPDX-License-Identifier: MIT
#include "io/CityJsonGeometry.h"

#include <cmath>

namespace loamap::prep::cityjson {

using nlohmann::json;

namespace {

double lodValue(const json &g) {
    if (!g.contains("lod")) return -1.0;
    const json &l = g["lod"];
    if (l.is_number()) return l.get<double>();
    if (l.is_string()) {
        try {
            return std::stod(l.get<std::string>());
        } catch (...) {
            return -1.0;
        }
    }
    return -1.0;
}

std::string lodText(const json &g) {
    const json &l = g["lod"];
    return l.is_string() ? l.get<std::string>() : l.dump();
}

// Appends each surface of `boundaries` at `depth` (MultiSurface: 1, Solid: 2, MultiSolid: 3)
// to `out`; false when the nesting is not arrays of indices. A surface with an index out of
// range is counted and left out.
bool collectRings(const json &b, int depth, std::vector<SurfaceRings> &out, std::size_t vertexCount,
                  std::uint64_t &badIndices) {
    if (!b.is_array()) return false;
    if (depth > 1) {
        for (const json &inner : b)
            if (!collectRings(inner, depth - 1, out, vertexCount, badIndices)) return false;
        return true;
    }
    for (const json &surface : b) {
        if (!surface.is_array() || surface.empty() || !surface[0].is_array()) return false;
        SurfaceRings rings;
        bool ok = true;
        for (const json &r : surface) {
            if (!r.is_array()) return false;
            std::vector<std::uint32_t> ring;
            for (const json &i : r) {
                if (!i.is_number_unsigned() || i.get<std::uint64_t>() >= vertexCount) {
                    ok = false;
                    break;
                }
                ring.push_back(std::uint32_t(i.get<std::uint64_t>()));
            }
            if (!ok) break;
            if (ring.size() >= 3 || rings.empty()) rings.push_back(std::move(ring));
        }
        if (!ok) {
            badIndices++;
            continue;
        }
        if (rings[0].size() >= 3) out.push_back(std::move(rings));
    }
    return true;
}

} // namespace

std::uint8_t lodTenths(const std::string &lod) {
    try {
        const double v = std::stod(lod);
        return v > 0.0 && v < 25.0 ? std::uint8_t(std::lround(v * 10.0)) : 0;
    } catch (...) {
        return 0;
    }
}

Surfaces surfacesOf(const json &object, const std::string &wanted, std::size_t vertexCount,
                    std::uint64_t &badIndices) {
    Surfaces s;
    if (!object.contains("geometry") || !object["geometry"].is_array()) return s;
    const json *best = nullptr;
    double bestLod = -2.0;
    for (const json &g : object["geometry"]) {
        if (!g.is_object() || !g.contains("boundaries") || !g.contains("type")) continue;
        if (!wanted.empty()) {
            if (g.contains("lod") && lodText(g) == wanted) best = &g;
            continue;
        }
        if (const double l = lodValue(g); l > bestLod) bestLod = l, best = &g;
    }
    if (!best) return s;
    const std::string type = (*best)["type"].is_string() ? (*best)["type"].get<std::string>() : "";
    const int depth = type == "MultiSurface" || type == "CompositeSurface" ? 1
                      : type == "Solid"                                    ? 2
                      : type == "MultiSolid" || type == "CompositeSolid"   ? 3
                                                                           : 0;
    if (depth == 0) return s;
    if (!collectRings((*best)["boundaries"], depth, s.surfaces, vertexCount, badIndices)) {
        s.surfaces.clear();
        return s;
    }
    s.lod = best->contains("lod") ? lodText(*best) : "";
    s.found = true;
    return s;
}

} // namespace loamap::prep::cityjson

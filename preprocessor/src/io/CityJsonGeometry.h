// SPDX-License-Identifier: MIT
// The geometry of a CityJSON object (CityJsonReader.cpp): the surfaces of its highest LoD (or
// --lod's) as rings of vertex indices, whatever the nesting of its geometry type.
#pragma once

#include "io/SurfaceMesh.h"

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace loamap::prep::cityjson {

// The geometry of the highest LoD present (or `wanted`), as surfaces of vertex indices.
struct Surfaces {
    std::vector<SurfaceRings> surfaces; ///< each: outer ring, then holes
    std::string lod;
    bool found = false;
    std::vector<std::vector<std::uint32_t>> outerRings() const {
        std::vector<std::vector<std::uint32_t>> out;
        for (const SurfaceRings &r : surfaces)
            out.push_back(r[0]);
        return out;
    }
};

/** "2.2" -> 22, "1" -> 10: the LoD in tenths (FSRC); 0 when it is not a number. */
std::uint8_t lodTenths(const std::string &lod);

/** The surfaces of `object`'s geometry with the highest LoD, or the LoD `wanted`;
 *  MultiSurface, CompositeSurface, Solid, MultiSolid and CompositeSolid. Surfaces with an
 *  index of `vertexCount` or above are counted in `badIndices` and left out; `found` is false
 *  when no geometry has a usable type and nesting. */
Surfaces surfacesOf(const nlohmann::json &object, const std::string &wanted,
                    std::size_t vertexCount, std::uint64_t &badIndices);

} // namespace loamap::prep::cityjson

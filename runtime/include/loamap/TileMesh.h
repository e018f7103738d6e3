// SPDX-License-Identifier: MIT
// A pack tile's mesh as the tile codecs decode it (runtime/src/codec/): what the tile cache
// uploads and what loamap-inspect checks and exports. For the tree only, never installed.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <utility>
#include <vector>

namespace loamap {

/** A decoded city or terrain tile: indexed triangles with a feature id per vertex. */
struct TileMesh {
    std::vector<glm::vec3> positions; ///< local ENU metres (z up)
    std::vector<glm::vec3> normals;
    std::vector<std::uint32_t> featureIds;
    std::vector<std::uint32_t> indices;
    /** Coarser versions of the tile for far views, after the tile's own indices, each coarser
     *  than the one before: indices [first, first + count), its rings and lines simplified
     *  within `toleranceM` (decodeTile with TileDecode::farVersions; empty otherwise). */
    struct Version {
        float toleranceM = 0.0f;
        std::uint32_t first = 0, count = 0;
    };
    std::vector<Version> versions;
    /** Each road line's feature (its surface, and its casing at id + 1) with its width on the
     *  ground (m); LOAMAP_prisms tiles. */
    std::vector<std::pair<std::uint32_t, float>> lineWidthsM;
    /** How many of `indices` are the tile's own (the rest: its versions). */
    std::size_t ownIndexCount() const {
        return versions.empty() ? indices.size() : versions.front().first;
    }
};

} // namespace loamap

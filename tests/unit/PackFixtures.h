// SPDX-License-Identifier: MIT
// Small manifests the pack-format tests build on.
#pragma once

#include <loamap/pack/Manifest.h>

#include <array>
#include <cstdint>

namespace loamap::test {

/** Two LOAs over `boundsM` at Monaco, one tile each: LOA 0 (`itemsLoa0` items) shown to 300 m,
 *  LOA 1 (`itemsLoa1`) from 225 m to 660 m. No features, landmarks or roads. */
inline pack::Manifest twoLoaManifest(std::array<double, 4> boundsM, std::uint32_t itemsLoa0,
                                     std::uint32_t itemsLoa1) {
    pack::Manifest m;
    m.origin = {43.7, 7.4, 0.0, boundsM};
    m.loas = {{0, itemsLoa0, {0, 0, 225, 300}, 0, 1}, {1, itemsLoa1, {225, 300, 570, 660}, 1, 1}};
    m.tiles.resize(2);
    m.tiles[1].loa = m.tiles[1].lastLoa = 1;
    return m;
}

} // namespace loamap::test

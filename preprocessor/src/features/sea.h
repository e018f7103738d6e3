// SPDX-License-Identifier: MIT
// The sea from the coastlines, and what lies at the pack's edge.
#pragma once

#include "model/model.h"

#include <vector>

namespace loamap::prep {

/** The sea: the faces of the extent cut by the coastlines (styleClass 8) that lie on their
 *  water side (right of the way). Open ends inside the extent (an extract's cut) are joined
 *  to its nearest edge. Empty without coastlines or when they split nothing. A `--bbox` cut's
 *  sea covers SourceData::cutRingM. */
struct SeaStats {
    double longestJoinM = 0.0;      ///< the longest join of an open coastline end to the edge
    std::size_t undecidedFaces = 0; ///< faces with as many water as land votes (kept as land)
};
std::vector<Polygon> seaFromCoastline(const SourceData &data, SeaStats *stats = nullptr);

/** What lies at the pack's edge (the EDGE section, for the land or water the runtime draws
 *  beyond the extent): `samples` points counter-clockwise around the box from (x0, y0), a
 *  quarter per side, each at the middle of its share and a thousandth of the side inside; 1
 *  where a water area (the sea included) covers it, else 0. */
std::vector<std::uint8_t> edgeWater(const SourceData &data, std::size_t samples = 128);

} // namespace loamap::prep

// SPDX-License-Identifier: MIT
// The sea from the coastlines.
#pragma once

#include "model/model.h"

#include <vector>

namespace loamap::prep {

/** The sea: the faces of the extent cut by the coastlines (styleClass 8) that lie on their
 *  water side (right of the way). Open ends inside the extent (an extract's cut) are joined
 *  to its nearest edge. Empty without coastlines or when they split nothing. */
struct SeaStats {
    double longestJoinM = 0.0;      ///< the longest join of an open coastline end to the edge
    std::size_t undecidedFaces = 0; ///< faces with as many water as land votes (kept as land)
};
std::vector<Polygon> seaFromCoastline(const SourceData &data, SeaStats *stats = nullptr);

} // namespace loamap::prep

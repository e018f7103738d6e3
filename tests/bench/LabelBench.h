// SPDX-License-Identifier: MIT
#pragma once

namespace loamap::bench {

/** Times label placement with `count` synthetic road-label candidates; prints one JSON object. */
int runLabelPlacementBench(int count);

} // namespace loamap::bench

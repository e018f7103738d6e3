// SPDX-License-Identifier: MIT
#pragma once

#include "model/model.h"

#include <cstdint>

namespace loamap::bench {

/** The finest threshold's cells of `copies` x `copies` copies of the city's roads and areas laid
 *  side by side (a road network that many times larger, no buildings), in windows of about
 *  `windowVertices` (0: over the whole extent) on `threads` threads: wall time, the process's
 *  memory before and at its peak, the windows per level; one JSON object. One configuration per
 *  process, so the peak is this configuration's (tools/bench-cell-windows.sh runs both). */
int runCellWindowBench(const prep::SourceData &city, int copies, std::uint32_t windowVertices,
                       int threads);

} // namespace loamap::bench

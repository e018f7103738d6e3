// SPDX-License-Identifier: MIT
#pragma once

#include "common/ViewArgs.h"

#include <loamap/pack/PackReader.h>

#include <memory>

namespace loamap::bench {

/** loamap-bench PACK --content on: the orbit of the view by two renderers, frames interleaved:
 *  labels alone, and labels with the POIs, `markers` markers and the attribution; prints both
 *  medians and their ratio as JSON. Reports, never asserts. */
Result<int> runContentBench(std::shared_ptr<const pack::PackReader> pack, const tools::View &view,
                            int frames, int markers);

} // namespace loamap::bench

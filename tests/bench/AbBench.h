// SPDX-License-Identifier: MIT
#pragma once

#include "common/ViewArgs.h"

#include <loamap/pack/PackReader.h>

#include <memory>
#include <string>

namespace loamap::bench {

/** loamap-bench PACK --ab JSON: the orbit of the view by two renderers, frames interleaved, in
 *  rounds: A with the view's options, B with the options document JSON applied over them
 *  (docs/style.md), e.g. {"landmarks": {"enabled": false}}; prints both medians and B / A.
 *  Reports, never asserts. */
Result<int> runAbBench(std::shared_ptr<const pack::PackReader> pack, const tools::View &view,
                       int frames, const std::string &json);

} // namespace loamap::bench

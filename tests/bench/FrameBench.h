// SPDX-License-Identifier: MIT
#pragma once

#include <loamap/Args.h>

namespace loamap::bench {

/** loamap-bench PACK [--frames N] [view options]: prints one JSON object. */
Result<int> runFrameBench(const tools::Args &args);

/** Valued options of the frame benchmark (view options plus --frames). */
std::set<std::string> frameBenchOptions();

} // namespace loamap::bench

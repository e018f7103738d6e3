// SPDX-License-Identifier: MIT
#pragma once

#include "common/ViewArgs.h"

#include <string>

namespace loamap::bench {

/** loamap-bench PACK --cold N: time to the first picture, N times: the pack opened and
 *  validated, a renderer made (programs compiled), and frames drawn until one is complete
 *  (every needed tile decoded and drawn), then glFinish. The GL context is the app's and made
 *  before. Prints the first and the median as JSON. Reports, never asserts. */
Result<int> runColdBench(const std::string &path, const tools::View &view, int runs);

} // namespace loamap::bench

// SPDX-License-Identifier: MIT
// Cell-based generalization (thesis 3.5-3.8): the LOAs, aggregation, the sparse-cell rule and
// landmarks.
#pragma once

#include "model/model.h"

#include <functional>

namespace loamap::prep {

class Split;

/** Runs cells, aggregation, the sparse-cell rule and landmarks for every LOA. */
Generalization generalize(const SourceData &data, const Settings &settings,
                          const std::function<void(double)> &onProgress = {});
/** The same, its maps shared by the ranks of `split` (split/Split.h): the result is the one
 *  process's on every rank. */
Generalization generalize(const SourceData &data, const Settings &settings, const Split &split,
                          const std::function<void(double)> &onProgress = {});

} // namespace loamap::prep

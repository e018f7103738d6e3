// SPDX-License-Identifier: MIT
// The lines the cell windows of a split reach (cells/windows.h), lent to the ranks that compute
// them where ranks hold part of the lines (keepOwnLinework, split/Lines.cpp): what the
// thresholds' cells (cells/thresholds.cpp) call around each round of windows, and for a
// threshold redone over the whole extent. Nothing to do in one process.
#pragma once

#include "cells/windows.h"
#include "split/Split.h"

#include <memory>
#include <vector>

namespace loamap::prep {

/** A window of a threshold's cells: the threshold's index, the window's tile in its round. */
struct WindowJob {
    std::size_t k;
    std::uint32_t tile;
};

/** The lines that the windows `jobs` of `round`, dealt to the groups by `cost` (as mapShared
 *  deals them), reach, lent to the ranks of each group; the linework `lw`'s pointers are set to
 *  them until the returned lines are dropped (unlend). Collective where lines were dropped. */
LentLines lendToWindows(const SourceData &data, std::vector<WindowLinework> &lw,
                        const std::vector<std::unique_ptr<CellWindows>> &grids, int round,
                        const std::vector<WindowJob> &jobs, const std::vector<double> &cost,
                        const Split &split);

/** The pointers to lent lines back to null, before the lines go. */
void unlend(std::vector<WindowLinework> &lw, const SourceData &data, const Split &split);

/** A threshold's whole linework for the ranks of `group` of a split whose ranks hold part of
 *  the lines (keepOwnLinework): what the cells over the whole extent read of it, the lines
 *  this rank does not hold lent to it (lendLines), as a SourceData of its roads, areas and
 *  barriers; on the other groups' ranks, nothing. For the threshold whose window CGAL could
 *  not build, redone over the whole extent. Collective. */
SourceData lendThresholdLinework(const SourceData &data, int minWeight, int group,
                                 const Split &split);

} // namespace loamap::prep

// SPDX-License-Identifier: MIT
// Cells (thesis 3.5): the faces bounded by the road network of a weight and up, and which cell an
// item lies in.
#pragma once

#include "model/model.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace loamap::prep {

/** Cells bounded by the roads of weight >= minWeight (bbox minus buffered lines and areas,
 *  each piece in a face of the arrangement, then morphological opening): over the whole
 *  extent, or in windows beyond Settings::cellWindowVertices (cells/windows.h). A CGAL failure in
 *  the arrangement keeps the (equal) buffer-difference cells and writes a message to `warning`
 *  when given. */
std::vector<Polygon> computeCells(const SourceData &data, int minWeight, const Settings &settings,
                                  std::string *warning = nullptr);
/** computeCells over the whole extent in its three steps, so they can run apart: the buffer
 *  difference before the opening, which works on one piece at a time (clip::opening; the whole
 *  area above kMaxWeight, never opened); the faces of the CGAL arrangement of the linework (an
 *  error when CGAL fails); the opened pieces that lie in a face (all of them when `faces` is
 *  null, and with a message in `warning` when it holds an error), ordered by centroid. */
std::vector<Polygon> cellPiecesBeforeOpening(const SourceData &data, int minWeight,
                                             const Settings &settings);
Result<std::vector<Polygon>> cellFaces(const SourceData &data, int minWeight);
std::vector<Polygon> cellsInFaces(std::vector<Polygon> pieces,
                                  const Result<std::vector<Polygon>> *faces,
                                  std::string *warning = nullptr);

/** Which of `cells` an item overlaps most: built once over the cells (a grid of their boxes,
 *  banded point tests), then asked concurrently. `cells` must outlive it. */
class CellLocator {
  public:
    explicit CellLocator(const std::vector<Polygon> &cells);
    ~CellLocator();
    /** Index of the cell that overlaps `item` most; nullopt when none does. */
    std::optional<std::uint32_t> locate(const Polygon &item) const;

  private:
    struct Impl;
    std::unique_ptr<Impl> mImpl;
};

class Split;
/** CellLocator::locate for every item, on `threads` threads, the items shared out among the
 *  ranks by their vertices (mapShared, split/Split.h). */
std::vector<std::optional<std::uint32_t>> assignToCells(const std::vector<Polygon> &items,
                                                        const std::vector<Polygon> &cells,
                                                        int threads, const Split &split);
/** Each building's cell (as assignToCells of its footprint), found on the rank that owns the
 *  building's shard (after keepOwnShards the only one holding the footprint), indexed like
 *  SourceData::buildings: rank 0 gets every building's (mapHeldBuildings). */
std::vector<std::optional<std::uint32_t>> assignBuildingsToCells(const SourceData &data,
                                                                 const std::vector<Polygon> &cells,
                                                                 int threads, const Split &split);
/** The same in one process. */
std::vector<std::optional<std::uint32_t>> assignToCells(const std::vector<Polygon> &items,
                                                        const std::vector<Polygon> &cells,
                                                        int threads = 1);

/** A point inside `poly`: its centroid when inside, else the centre of one of its triangles. */
glm::dvec2 interiorPoint(const Polygon &poly);

} // namespace loamap::prep

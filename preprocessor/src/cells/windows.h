// SPDX-License-Identifier: MIT
// Every road-weight threshold's cells (thesis 3.3–3.5), and the windows a threshold with many
// roads is computed in.
//
// A threshold's cells are the pieces of (extent − buffered roads − buffered areas), each in one
// face of the arrangement of the linework. Computed over the whole extent, the finest
// threshold is one Clipper pass and one CGAL arrangement over every road: for a country, more
// than one machine's memory, and one job however many ranks. So a threshold whose linework
// exceeds Settings::cellWindowVertices is computed in windows: the tiles of a quadtree level
// over the extent (the level where a tile's share is within the budget), each grown by a
// margin of an eighth of a tile, each one job holding only the linework that reaches it.
//
// A face of the whole arrangement that lies inside a window is a face of the window's
// arrangement too, with the same vertices (CGAL's constructions are exact, and the roads that
// reach it are all there), and the pieces inside it are the same pieces (up to Clipper's
// rounding, a centimetre). So:
//  * a window's face "holds" when its box lies inside the window (a millimetre inside the
//    sides that are not the extent's); a face cut by the window does not;
//  * a face that holds in some window is emitted, with its pieces, by one window only: of the
//    windows computed, those of the first round where one holds it, the lowest tile. Every
//    window decides alone from the face's box, and they agree: two windows' boxes of one face
//    differ at most by the rounding of an exact vertex to a double, which matters only for a
//    face within that rounding of a window's millimetre line;
//  * a finest window with a piece in a face that does not hold starts a chain at a point of
//    that piece: the next round's window of the point is computed (CellWindows: the same
//    level's grid shifted by a third of a tile, then the next level up), and so on while the
//    point's face does not hold there. The last round is the extent itself, where every face
//    holds, so every piece is emitted exactly once, and a face is computed in the first window
//    that can hold it: a park 600 m across in a 50 m street grid needs one window of 800 m, not
//    the extent. Such a later window cuts the buffers out of its emitted faces' boxes only.
// The windows, the rounds and the rule depend on the data and the settings only, never on the
// rank or thread count: loamap-pack computes the same windows, and the pack stays
// byte-identical for any split. A threshold within the budget is one window, the extent: the
// cells as before windows (the bundled cities at the default budget).
#pragma once

#include "model/model.h"
#include "split/Split.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace loamap::prep {

class Split;

/** The windows of a threshold, in rounds. Round 0 is the finest level L: 2^L x 2^L tiles over
 *  the extent. Round 1 is level L-1, rounds 2 and 3 its grid shifted by a third and two thirds
 *  of a tile (diagonally; one more tile per side, the edge ones cut), rounds 4..6 level L-2 the
 *  same way, and so on; the last round, 3L-2, is level 0: the extent itself. (Level L has no
 *  shifted rounds: they would compute nearly every finest tile again for the faces a little
 *  larger than a margin, which level L-1's quarter as many windows hold too.) A box smaller than a
 * third of a tile crosses the lines of at most one of a level's three grids in each direction, so a
 *  tile of one of them holds it: no line stays a tile boundary round after round (the
 *  quadtree's midlines would, up to the extent). Tiles are numbered row by row from the
 *  south-west; a window is its tile grown by an eighth of a tile of its level on each side,
 *  cut to the extent. */
class CellWindows {
  public:
    CellWindows(const std::array<double, 4> &extentM, int finest);
    int finest() const { return mFinest; }
    int rounds() const { return mFinest == 0 ? 1 : 3 * mFinest - 1; }
    int levelOf(int round) const;
    int shiftOf(int round) const; ///< in thirds of a tile
    std::uint32_t perSide(int round) const;
    std::uint32_t tiles(int round) const { return perSide(round) * perSide(round); }
    std::array<double, 4> tile(int round, std::uint32_t t) const;
    std::array<double, 4> window(int round, std::uint32_t t) const;
    std::uint32_t tileOf(int round, glm::dvec2 p) const;
    /** Whether a face with box `faceM` holds in window (round, t): inside it, a millimetre
     *  inside each side that is not the extent's. */
    bool holds(int round, std::uint32_t t, const std::array<double, 4> &faceM) const;
    /** Whether window (round, t) emits the face with box `faceM`: among the computed windows
     *  (`computed[round][tile]`, rounds 0..round final), those of the first round where one
     *  holds it, the lowest tile. */
    bool emits(int round, std::uint32_t t, const std::array<double, 4> &faceM,
               const std::vector<std::vector<std::uint8_t>> &computed) const;

  private:
    std::array<double, 4> mExtent;
    int mFinest = 0;
};

/** The finest window level of the cells of road weight >= minWeight: the least level where
 *  the linework (road, area and barrier vertices) per tile is within
 *  Settings::cellWindowVertices, at most 8; 0 (one window, the extent) when that is 0, without
 *  the arrangement (Settings::cellsFromArrangement), and above kMaxWeight. */
int cellWindowLevel(const SourceData &data, int minWeight, const Settings &settings,
                    const Split &split = Split::local());

/** Boxes bucketed by the finest tiles of a CellWindows grid they meet (compressed rows), so a
 *  window finds the boxes that meet it among those of the tiles it covers, not among all: a
 *  country's windows times its lines would be about 10^9 box tests. */
class BoxIndex {
  public:
    BoxIndex() = default;
    BoxIndex(std::vector<std::array<double, 4>> boxes, const CellWindows &grid);
    std::size_t size() const { return mBoxes.size(); }
    const std::array<double, 4> &box(std::size_t k) const { return mBoxes[k]; }
    /** The indices of the boxes that meet `box`, ascending, each once. */
    std::vector<std::uint32_t> meeting(const std::array<double, 4> &box) const;

  private:
    std::vector<std::array<double, 4>> mBoxes;
    const CellWindows *mGrid = nullptr;
    std::uint32_t mN = 0;                        ///< finest tiles per side
    std::vector<std::uint32_t> mStart, mEntries; ///< tile t's boxes: [mStart[t], mStart[t + 1])
};

/** One threshold's linework, each line with the box its buffer reaches (built once: a window
 *  takes the lines whose box meets it, through the indices). Points into `data`; on a rank of
 *  a split that does not hold a line (roadHeld, areaHeld: split/Holding.h) the pointer is null
 * until the line is lent to it (lendLines, split/Split.h) for the windows its group computes. */
struct WindowLinework {
    std::vector<const std::vector<glm::dvec2> *> roads;
    std::vector<std::uint32_t> roadIndex; ///< into SourceData::roads
    std::vector<std::uint32_t> roadVertices;
    std::vector<double> halfWidthM;
    BoxIndex roadBoxes;                ///< each road's box, over the grid's finest tiles
    std::vector<const Polygon *> open; ///< areas, and barriers at the finest threshold
    /** Into SourceData::areas, then (from areas.size() on) into SourceData::barriers. */
    std::vector<std::uint32_t> openIndex;
    std::vector<std::uint32_t> openVertices; ///< of the outer ring
    BoxIndex openBoxes;
};
/** The linework of weight >= minWeight, indexed on `grid` (which it must not outlive). */
WindowLinework windowLinework(const SourceData &data, int minWeight, const Settings &settings,
                              const CellWindows &grid, const Split &split);

/** A window's answer: the pieces (before the opening) of the faces it emits, the points whose
 *  next round's windows must be computed (a point inside a piece of each face that goes on
 *  beyond this window), and CGAL's message when its arrangement failed. */
struct WindowCells {
    std::vector<Polygon> pieces;
    std::vector<glm::dvec2> next;
    std::string error;
};
/** Window (round, t) of the cells of road weight >= minWeight: its buffer difference and its
 *  arrangement over the linework that reaches it, each piece in its face. In round 0 every
 *  piece of a face that does not hold starts a chain at its probe point; later windows are
 *  computed for the chains' points that reached their tile (`requests`) and pass on those
 *  whose face still does not hold. */
WindowCells cellsOfWindow(const WindowLinework &linework, const Settings &settings,
                          const CellWindows &windows, int round, std::uint32_t t,
                          const std::vector<std::vector<std::uint8_t>> &computed,
                          const std::vector<glm::dvec2> &requests, int minWeight);

/** Any window's estimated cost in O(1): the linework vertices per finest tile (by the centre
 *  of each line's box), summed over the tiles it covers. */
class WindowCost {
  public:
    WindowCost(const WindowLinework &linework, const CellWindows &windows);
    double of(int round, std::uint32_t t) const;

  private:
    const CellWindows &mWin;
    std::uint32_t mN = 1;
    std::vector<double> mSum;
};

/** What thresholdCells did with one threshold's windows, for tests and the report. */
struct WindowStats {
    std::vector<std::uint32_t> computedPerRound; ///< windows computed in round 0..3 x finest
    /** A threshold within the budget: the windows' round its two steps filled (the first whose
     *  largest window is more than a worker's share of it); -1: a map of their own. */
    int stepsInRound = -1;
};

/** The cells of every threshold (computeCells of each), the work shared out on `split`: the
 *  thresholds within the budget as two jobs each (the buffer difference and the faces), the
 *  others window by window, level by level (the two jobs then fill the workers of the first
 *  round whose windows cannot: WindowStats::stepsInRound); then every piece opened on its own.
 * Warnings (an arrangement CGAL could not build: cells from the difference) go to `warnings`. */
std::vector<std::vector<Polygon>> thresholdCells(const SourceData &data,
                                                 const std::vector<int> &thresholds,
                                                 const Settings &settings, const Split &split,
                                                 int threads, std::vector<std::string> *warnings,
                                                 std::vector<WindowStats> *stats = nullptr);

/** thresholdCells of one threshold in one process, with the windows' statistics. */
std::vector<Polygon> windowedCells(const SourceData &data, int minWeight, const Settings &settings,
                                   WindowStats *stats = nullptr);

} // namespace loamap::prep

// SPDX-License-Identifier: MIT
// Every threshold's cells on a split (see cells/windows.h): the thresholds in one window as
// before, the others window by window, then every piece opened.
#include "cells/cells.h"
#include "cells/windows.h"
#include "geom/clip.h"
#include "split/Split.h"
#include "split/WindowLines.h"

#include <loamap/Parallel.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <memory>

namespace loamap::prep {

void write(wire::Writer &w, const WindowCells &c) {
    wire::write(w, c.pieces), w.pods(c.next), w.str(c.error);
}
bool read(wire::Reader &r, WindowCells &c) {
    return wire::read(r, c.pieces) && r.pods(c.next) && r.str(c.error);
}

namespace {

// One step of a threshold's cells over the whole extent (the buffer difference, or the
// arrangement's faces), as it travels between ranks.
struct CellStep {
    Result<std::vector<Polygon>> polygons = std::vector<Polygon>{};
};
void write(wire::Writer &w, const CellStep &t) {
    w.pod(std::uint8_t(t.polygons ? 1 : 0));
    if (t.polygons)
        wire::write(w, *t.polygons);
    else
        w.str(t.polygons.error().message);
}
bool read(wire::Reader &r, CellStep &t) {
    std::uint8_t ok = 0;
    if (!r.pod(ok)) return false;
    if (ok) {
        std::vector<Polygon> p;
        if (!wire::read(r, p)) return false;
        t.polygons = std::move(p);
        return true;
    }
    Error e;
    e.code = ErrorCode::Internal;
    if (!r.str(e.message)) return false;
    t.polygons = tl::unexpected(std::move(e));
    return true;
}

// A job of a windows' round: a window, or one of the steps over the whole extent that fill a
// round whose windows cannot keep every worker busy (StepFill).
struct RoundAnswer {
    WindowCells window;
    CellStep step;
};
void write(wire::Writer &w, const RoundAnswer &a) { write(w, a.window), write(w, a.step); }
bool read(wire::Reader &r, RoundAnswer &a) { return read(r, a.window) && read(r, a.step); }

// The steps over the whole extent (the thresholds within the window budget), which need no
// window's answer: they wait for the first round of windows whose largest job is more than a
// worker's share of the round (the last rounds are a few windows, the extent's one each), and
// fill the workers that would wait; those that found no such round run after the windows.
struct StepFill {
    std::vector<std::size_t> pending; // step indices
    std::vector<double> cost;         // per step
    std::function<CellStep(std::size_t)> run;
    std::vector<CellStep> done; // per step
    int round = -1;             // where they ran
};

// The estimated cost of each step over the whole extent, in road-line vertices: the
// difference costs those of the roads it buffers and 0.3 per area vertex (the area offsets),
// the faces 0.37 per road and 0.7 per area vertex (every threshold's arrangement holds the
// area rings). Fitted on the 23k-building Monaco extract, where they predict each job within
// 0.05 s of 0.05–0.28 s. Thresholds in windows cost nothing here.
std::vector<double> cellStepCosts(const SourceData &data, const std::vector<int> &thresholds,
                                  const std::vector<int> &finest, const Split &split) {
    std::vector<double> cost(2 * thresholds.size(), 0.0);
    double areaVertices = 0.0;
    for (std::size_t i = 0; i < data.areas.size(); ++i)
        areaVertices += double(areaSummary(data, split, i).vertices);
    for (std::size_t k = 0; k < thresholds.size(); ++k) {
        if (thresholds[k] > kMaxWeight || finest[k] > 0) continue;
        double roadVertices = 0.0;
        for (std::size_t i = 0; i < data.roads.size(); ++i)
            if (data.roads[i].weight >= thresholds[k])
                roadVertices += double(roadSummary(data, split, i).vertices);
        cost[2 * k] = roadVertices + 0.3 * areaVertices;
        cost[2 * k + 1] = 0.37 * roadVertices + 0.7 * areaVertices;
    }
    return cost;
}

// The pieces (before the opening) of the thresholds with windows, round by round: one map
// per round over the windows computed in it (every threshold's together), whose answers say
// which windows the next round computes.
void windowedPieces(const SourceData &data, const std::vector<int> &thresholds,
                    const std::vector<int> &finest, const Settings &s, const Split &split,
                    int threads, std::vector<std::vector<Polygon>> &pieces,
                    std::vector<std::string> &failed, std::vector<WindowStats> &stats,
                    StepFill &fill) {
    const std::size_t n = thresholds.size();
    std::vector<std::unique_ptr<CellWindows>> grids(n);
    std::vector<WindowLinework> lw(n);
    std::vector<std::unique_ptr<WindowCost>> counts(n);
    std::vector<std::vector<std::vector<std::uint8_t>>> computed(n); // [threshold][round][tile]
    // The chains' points that reached each window: [threshold][round] tile -> points.
    std::vector<std::vector<std::map<std::uint32_t, std::vector<glm::dvec2>>>> requests(n);
    int rounds = 0;
    for (std::size_t k = 0; k < n; ++k) {
        if (finest[k] == 0) continue;
        grids[k] = std::make_unique<CellWindows>(data.cellExtentM(), finest[k]);
        lw[k] = windowLinework(data, thresholds[k], s, *grids[k], split);
        counts[k] = std::make_unique<WindowCost>(lw[k], *grids[k]);
        const int kRounds = grids[k]->rounds();
        computed[k].resize(std::size_t(kRounds));
        requests[k].resize(std::size_t(kRounds));
        for (int r = 0; r < kRounds; ++r)
            computed[k][r].assign(grids[k]->tiles(r), r == 0 ? 1 : 0);
        stats[k].computedPerRound.assign(std::size_t(kRounds), 0);
        rounds = std::max(rounds, kRounds);
    }
    using Job = WindowJob;
    // Where ranks hold part of the lines, each window is dealt to a rank, not to a node: a rank
    // borrows only its own windows' lines.
    // A round of few windows (its largest more than a worker's share: the top rounds), and the
    // round of the extent's windows, go to the node's counter instead, their lines lent to
    // every rank of the node: they are what one of its arrangements is built from anyway, and
    // the static deal by estimate left a rank waiting for the largest.
    const RanksAsGroups perRank(split);
    for (int r = 0; r < rounds; ++r) {
        std::vector<Job> jobs;
        std::vector<double> cost;
        for (std::size_t k = 0; k < n; ++k) {
            if (finest[k] == 0 || r >= grids[k]->rounds() || !failed[k].empty()) continue;
            for (std::uint32_t t = 0; t < computed[k][r].size(); ++t)
                if (computed[k][r][t]) {
                    jobs.push_back({k, t});
                    cost.push_back(counts[k]->of(r, t));
                    ++stats[k].computedPerRound[r];
                }
        }
        if (jobs.empty()) continue; // the same on every rank: the jobs follow from the answers
        // The steps fill a round whose largest window is more than a worker's share of it.
        std::vector<std::size_t> filled;
        double total = 0.0, largest = 0.0;
        for (const double c : cost)
            total += c, largest = std::max(largest, c);
        const bool few = largest * double(workersOf(split, threads)) > total;
        // The extent's windows (each threshold's last round) reach every line of their
        // threshold, the finest's all of them, which the rank taking that window holds anyway.
        const bool extents = std::all_of(jobs.begin(), jobs.end(), [&](const Job &job) {
            return r + 1 == grids[job.k]->rounds();
        });
        if (few && !fill.pending.empty()) {
            filled.swap(fill.pending);
            fill.round = r;
            for (const std::size_t t : filled)
                cost.push_back(fill.cost[t]);
        }
        const Split &ranks =
            linesTravel(split) && !few && !extents ? static_cast<const Split &>(perRank) : split;
        static const std::vector<glm::dvec2> none;
        std::vector<RoundAnswer> answers;
        {
            // The windows come first in `cost`, as lendToWindows deals them.
            const LentLines lent = lendToWindows(data, lw, grids, r, jobs, cost, ranks);
            answers = mapShared<RoundAnswer>(ranks, cost, threads, [&](std::size_t j) {
                RoundAnswer a;
                if (j >= jobs.size()) {
                    a.step = fill.run(filled[j - jobs.size()]);
                    return a;
                }
                const Job &job = jobs[j];
                const auto &reached = requests[job.k][r];
                const auto at = reached.find(job.tile);
                a.window =
                    cellsOfWindow(lw[job.k], s, *grids[job.k], r, job.tile, computed[job.k],
                                  at == reached.end() ? none : at->second, thresholds[job.k]);
                return a;
            });
            unlend(lw, data, split);
        }
        for (std::size_t j = 0; j < filled.size(); ++j)
            fill.done[filled[j]] = std::move(answers[jobs.size() + j].step);
        for (std::size_t j = 0; j < jobs.size(); ++j) {
            const Job &job = jobs[j];
            WindowCells &answer = answers[j].window;
            if (!answer.error.empty() && failed[job.k].empty()) failed[job.k] = answer.error;
            for (Polygon &p : answer.pieces)
                pieces[job.k].push_back(std::move(p));
            if (r + 1 >= grids[job.k]->rounds()) continue;
            for (const glm::dvec2 &q : answer.next) {
                const std::uint32_t t = grids[job.k]->tileOf(r + 1, q);
                computed[job.k][r + 1][t] = 1;
                requests[job.k][r + 1][t].push_back(q);
            }
        }
    }
}

// Every threshold's pieces opened one at a time: the opening is a third to a half of a
// threshold's work and works on one piece at a time (clip::opening), so the pieces of every
// threshold make one map whose largest job is one piece, not one threshold. Returns each
// threshold's opened pieces, in the order clip::opening gives them.
std::vector<std::vector<Polygon>> openPieces(std::vector<std::vector<Polygon>> pieces,
                                             const std::vector<int> &thresholds, const Settings &s,
                                             const Split &split, int threads) {
    std::vector<std::pair<std::size_t, std::size_t>> jobs; // (threshold, piece)
    std::vector<double> cost;
    for (std::size_t k = 0; k < pieces.size(); ++k) {
        if (thresholds[k] > kMaxWeight) continue; // the whole area: never opened
        for (std::size_t i = 0; i < pieces[k].size(); ++i) {
            double n = double(pieces[k][i].outer.size());
            for (const Ring &h : pieces[k][i].holes)
                n += double(h.size());
            jobs.emplace_back(k, i);
            cost.push_back(n * std::log2(2.0 + n)); // offsets sweep: n log n
        }
    }
    std::vector<std::vector<Polygon>> opened =
        mapShared<std::vector<Polygon>>(split, cost, threads, [&](std::size_t j) {
            return clip::opening({pieces[jobs[j].first][jobs[j].second]}, s.openingRadiusM);
        });
    std::vector<std::vector<Polygon>> out(pieces.size());
    for (std::size_t k = 0; k < pieces.size(); ++k)
        if (thresholds[k] > kMaxWeight) out[k] = std::move(pieces[k]);
    for (std::size_t j = 0; j < jobs.size(); ++j)
        for (Polygon &p : opened[j])
            out[jobs[j].first].push_back(std::move(p));
    return out;
}

std::vector<std::vector<Polygon>> cellsWithStats(const SourceData &data,
                                                 const std::vector<int> &thresholds,
                                                 const Settings &s, const Split &split, int threads,
                                                 std::vector<std::string> *warnings,
                                                 std::vector<WindowStats> &stats) {
    const std::size_t n = thresholds.size();
    std::vector<int> finest(n);
    for (std::size_t k = 0; k < n; ++k)
        finest[k] = cellWindowLevel(data, thresholds[k], s, split);
    // The thresholds in one window: their two steps concurrently, in a map of their own or, with
    // thresholds in windows, in the windows' rounds (StepFill).
    StepFill fill;
    fill.cost = cellStepCosts(data, thresholds, finest, split);
    fill.run = [&](std::size_t j) {
        CellStep t;
        const int w = thresholds[j / 2];
        if (finest[j / 2] > 0) return t; // in windows
        if (j % 2 == 0)
            t.polygons = cellPiecesBeforeOpening(data, w, s);
        else if (s.cellsFromArrangement && w <= kMaxWeight)
            t.polygons = cellFaces(data, w);
        return t;
    };
    fill.done.resize(2 * n);
    const bool windowed = std::any_of(finest.begin(), finest.end(), [](int f) { return f > 0; });
    for (std::size_t j = 0; j < 2 * n; ++j)
        if (!windowed || finest[j / 2] == 0) fill.pending.push_back(j);
    auto runPending = [&] {
        std::vector<double> cost;
        for (const std::size_t j : fill.pending)
            cost.push_back(fill.cost[j]);
        auto done = mapShared<CellStep>(split, cost, threads,
                                        [&](std::size_t i) { return fill.run(fill.pending[i]); });
        for (std::size_t i = 0; i < fill.pending.size(); ++i)
            fill.done[fill.pending[i]] = std::move(done[i]);
        fill.pending.clear();
    };
    if (!windowed) runPending();
    std::vector<std::vector<Polygon>> pieces(n);
    std::vector<std::string> failed(n);
    stats.assign(n, {});
    windowedPieces(data, thresholds, finest, s, split, threads, pieces, failed, stats, fill);
    if (!fill.pending.empty()) runPending(); // no round to fill
    std::vector<CellStep> &steps = fill.done;
    for (std::size_t k = 0; k < n; ++k)
        if (finest[k] == 0) {
            pieces[k] = std::move(*steps[2 * k].polygons);
            stats[k].stepsInRound = fill.round;
        }
    // A window whose arrangement failed: that threshold's cells from the difference over the
    // whole extent, as when the whole extent's arrangement fails.
    std::vector<std::size_t> redo;
    for (std::size_t k = 0; k < n; ++k)
        if (!failed[k].empty()) redo.push_back(k);
    if (!redo.empty()) {
        std::vector<double> cost(redo.size(), 1.0);
        // Where ranks hold part of the lines, each redo's group gets its threshold's every line.
        std::vector<SourceData> whole(redo.size());
        const RanksAsGroups perRank(split); // each redo's lines to one rank
        const bool linesLent = linesTravel(split);
        const Split &ranks = linesLent ? static_cast<const Split &>(perRank) : split;
        if (linesLent) {
            const std::vector<int> group = dealLargestFirst(cost, ranks.groups());
            for (std::size_t j = 0; j < redo.size(); ++j)
                whole[j] = lendThresholdLinework(data, thresholds[redo[j]], group[j], ranks);
        }
        auto again = mapShared<CellStep>(ranks, cost, threads, [&](std::size_t j) {
            return CellStep{
                cellPiecesBeforeOpening(linesLent ? whole[j] : data, thresholds[redo[j]], s)};
        });
        for (std::size_t j = 0; j < redo.size(); ++j)
            pieces[redo[j]] = std::move(*again[j].polygons);
    }
    pieces = openPieces(std::move(pieces), thresholds, s, split, threads);
    std::vector<std::vector<Polygon>> cells(n);
    std::vector<std::string> cellWarnings(n);
    parallelFor(n, threads, [&](std::size_t k) {
        if (thresholds[k] > kMaxWeight)
            cells[k] = std::move(pieces[k]); // the whole area
        else if (!failed[k].empty()) {
            cells[k] = cellsInFaces(std::move(pieces[k]), nullptr);
            cellWarnings[k] = failed[k] + "; cells taken from the buffer difference";
        } else if (finest[k] > 0) // in windows: the faces were found before the opening
            cells[k] = cellsInFaces(std::move(pieces[k]), nullptr);
        else
            cells[k] = cellsInFaces(std::move(pieces[k]),
                                    s.cellsFromArrangement ? &steps[2 * k + 1].polygons : nullptr,
                                    &cellWarnings[k]);
    });
    if (warnings)
        for (std::string &w : cellWarnings)
            if (!w.empty()) warnings->push_back(std::move(w));
    return cells;
}

} // namespace

std::vector<std::vector<Polygon>> thresholdCells(const SourceData &data,
                                                 const std::vector<int> &thresholds,
                                                 const Settings &s, const Split &split, int threads,
                                                 std::vector<std::string> *warnings,
                                                 std::vector<WindowStats> *stats) {
    std::vector<WindowStats> all;
    auto cells = cellsWithStats(data, thresholds, s, split, threads, warnings, all);
    if (stats) *stats = std::move(all);
    return cells;
}

std::vector<Polygon> windowedCells(const SourceData &data, int minWeight, const Settings &s,
                                   WindowStats *stats) {
    std::vector<WindowStats> all;
    auto cells = cellsWithStats(data, {minWeight}, s, Split::local(), resolveThreads(s.threads),
                                nullptr, all);
    if (stats) *stats = all[0];
    return std::move(cells[0]);
}

} // namespace loamap::prep

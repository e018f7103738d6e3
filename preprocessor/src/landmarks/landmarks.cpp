// SPDX-License-Identifier: MIT
// Landmarks (thesis 4.2–4.3): local height outliers within their cell, the skyline's peaks
// around them, tagged buildings, and a spatially balanced hierarchy by Delaunay-neighbour
// voting.
#include "landmarks/landmarks.h"

#include "cgal/Cgal.h"
#include "geom/polygon.h"
#include "model/model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace loamap::prep {

double visibilityEndM(int weightClass) {
    static constexpr double kEnds[] = {2000.0, 5000.0, 10000.0, 30000.0, 100000.0};
    if (weightClass < 0) weightClass = 0;
    if (weightClass >= 5) return std::numeric_limits<double>::infinity();
    return kEnds[weightClass];
}

double landmarkRadiusM(const Building &b) {
    double r = 0.0;
    for (const auto &v : b.footprint().outer)
        r = std::max(r, glm::length(v - b.centroidM));
    return r;
}

double prominenceRadiusM(const SourceData &data, const std::vector<Polygon> &cells,
                         const std::vector<std::optional<std::uint32_t>> &cellOf) {
    // The typical cell a building stands in (median over the buildings of its cell's side).
    std::vector<double> cellSide(cells.size(), -1.0), sides;
    for (std::size_t i = 0; i < data.buildings.size() && i < cellOf.size(); ++i) {
        if (!cellOf[i] || *cellOf[i] >= cells.size()) continue;
        double &c = cellSide[*cellOf[i]];
        if (c < 0.0) c = std::sqrt(std::max(0.0, area(cells[*cellOf[i]])));
        sides.push_back(c);
    }
    if (sides.empty()) return 0.0;
    std::nth_element(sides.begin(), sides.begin() + std::ptrdiff_t(sides.size() / 2), sides.end());
    return kProminenceCells * sides[sides.size() / 2];
}

std::vector<bool> skylinePeaks(const std::vector<Building> &buildings, double radiusM) {
    std::vector<bool> peak(buildings.size(), false);
    if (!(radiusM > 0.0) || buildings.empty()) return peak;
    // Radius-sized bins over the buildings, sorted by bin: only the bins that hold one exist
    // (a sparse extent costs what its buildings cost).
    std::vector<std::pair<std::uint64_t, std::size_t>> bins; // bin key, building
    auto binOf = [&](glm::dvec2 p) {
        return std::array<std::int64_t, 2>{std::int64_t(std::floor(p.x / radiusM)),
                                           std::int64_t(std::floor(p.y / radiusM))};
    };
    auto key = [](std::int64_t x, std::int64_t y) {
        return std::uint64_t(std::uint32_t(std::int32_t(x))) << 32 | std::uint32_t(std::int32_t(y));
    };
    std::vector<std::size_t> measured; // the candidates; all buildings are the surroundings
    for (std::size_t i = 0; i < buildings.size(); ++i) {
        if (!buildings[i].heightDefaulted && buildings[i].heightM > 0.0) measured.push_back(i);
        const auto c = binOf(buildings[i].centroidM);
        bins.emplace_back(key(c[0], c[1]), i);
    }
    std::sort(bins.begin(), bins.end());
    // The city's typical height, as drawn: a peak is at least kSkylineFloor times it.
    std::vector<double> heights;
    for (const Building &b : buildings)
        heights.push_back(b.heightM);
    std::nth_element(heights.begin(), heights.begin() + std::ptrdiff_t(heights.size() / 2),
                     heights.end());
    const double floorM = kSkylineFloor * heights[heights.size() / 2];
    for (std::size_t i : measured) {
        const Building &b = buildings[i];
        if (b.heightM < floorM) continue;
        const auto c = binOf(b.centroidM);
        bool tallest = true;
        double runnerUp = 0.0;
        for (std::int64_t y = c[1] - 1; tallest && y <= c[1] + 1; ++y)
            for (std::int64_t x = c[0] - 1; tallest && x <= c[0] + 1; ++x) {
                const std::uint64_t k = key(x, y);
                auto at =
                    std::lower_bound(bins.begin(), bins.end(), std::make_pair(k, std::size_t(0)));
                for (; at != bins.end() && at->first == k; ++at) {
                    const std::size_t j = at->second;
                    const Building &o = buildings[j];
                    if (j == i || glm::distance(o.centroidM, b.centroidM) > radiusM) continue;
                    if (o.heightM >= b.heightM) {
                        tallest = false;
                        break;
                    }
                    runnerUp = std::max(runnerUp, o.heightM);
                }
            }
        peak[i] = tallest && b.heightM >= kSkylineStep * runnerUp;
    }
    return peak;
}

std::vector<LandmarkInfo> detectLandmarks(const SourceData &data, const std::vector<Polygon> &cells,
                                          const std::vector<std::optional<std::uint32_t>> &cellOf,
                                          const Settings &s) {
    // Per-cell statistics of all buildings (the landmark test uses the cell as it was).
    std::vector<Cell> stats(cells.size());
    for (std::size_t i = 0; i < data.buildings.size(); ++i) {
        if (!cellOf[i]) continue;
        const Building &b = data.buildings[i];
        Cell &c = stats[*cellOf[i]];
        c.sumHA += b.heightM * b.areaM2;
        c.sumA += b.areaM2;
        c.sumH2A += b.heightM * b.heightM * b.areaM2;
    }
    const std::set<std::int64_t> extra(s.extraLandmarkIds.begin(), s.extraLandmarkIds.end());
    const std::vector<bool> peaks =
        skylinePeaks(data.buildings, prominenceRadiusM(data, cells, cellOf));
    std::vector<LandmarkInfo> out;
    for (std::size_t i = 0; i < data.buildings.size(); ++i) {
        const Building &b = data.buildings[i];
        bool geometric = false;
        if (cellOf[i] && !b.heightDefaulted) {
            const Cell &c = stats[*cellOf[i]];
            // |h - mean| > k sigma as the issue states, but only above the mean: a kiosk
            // among towers is an outlier too, yet nobody navigates by it.
            geometric = c.sigma() > 0.0 && b.heightM > c.mean() &&
                        std::abs(b.heightM - c.mean()) > s.landmarkK * c.sigma();
        }
        if (!geometric && !peaks[i] && !b.taggedLandmark && !extra.count(b.osmId)) continue;
        LandmarkInfo l;
        l.building = i;
        l.record = b.record();
        // Salience: height times footprint extent, tags double it per class.
        l.weight = b.heightM * std::sqrt(b.areaM2) * (1.0 + b.tagClass);
        l.radiusM = landmarkRadiusM(b);
        out.push_back(l);
    }
    return out;
}

void buildLandmarkHierarchy(std::vector<LandmarkInfo> &lms, const Settings &s,
                            std::string *warning) {
    // Level 0 holds all; each round, every member votes for the most salient of itself and
    // its Delaunay neighbours; voted members form the next level. Stop when a round does not
    // shrink the set (or one is left).
    std::vector<std::uint32_t> current(lms.size());
    for (std::uint32_t i = 0; i < lms.size(); ++i)
        current[i] = i;
    std::uint32_t level = 0;
    while (current.size() > 1) {
        std::vector<glm::dvec2> pts;
        for (auto i : current)
            pts.push_back(lms[i].record.centroidM);
        const auto voters =
            cgal::delaunayNeighbours(pts, "landmark hierarchy level " + std::to_string(level + 1));
        if (!voters) {
            if (warning)
                *warning = voters.error().message + "; the hierarchy stops at level " +
                           std::to_string(level);
            break;
        }
        const auto &nb = *voters;
        std::vector<bool> voted(current.size(), false);
        for (std::size_t k = 0; k < current.size(); ++k) {
            std::size_t best = k;
            for (auto n : nb[k])
                if (lms[current[n]].weight > lms[current[best]].weight ||
                    (lms[current[n]].weight == lms[current[best]].weight &&
                     current[n] < current[best]))
                    best = n;
            voted[best] = true;
        }
        std::vector<std::uint32_t> next;
        for (std::size_t k = 0; k < current.size(); ++k)
            if (voted[k]) next.push_back(current[k]);
        if (next.size() >= current.size()) break;
        ++level;
        for (auto i : next)
            lms[i].level = level;
        current = std::move(next);
    }
    const double tanHalf = std::tan(glm::radians(s.fovYDeg) * 0.5);
    for (LandmarkInfo &l : lms) {
        const Building &b = l.record;
        int base = b.tagClass; // 0 neighbourhood, 1 district, 2 city
        if (b.heightM >= 100.0) base = std::max(base, 2);
        l.weightClass = std::min(5, base + int(l.level));
        l.dEndM = visibilityEndM(l.weightClass);
        // Projected size = extent * viewPx / (2 d tan(fov/2)) drops to legiblePx at d_start.
        // The extent is the larger of height and footprint diameter: a wide, low palace stays
        // legible far longer than a slim tower of its height, and scaling it up from a
        // height-only d_start would blow its footprint (and distortion zone) up to city size.
        const double extent = std::max(b.heightM, 2.0 * l.radiusM);
        const double dLegible = extent * s.viewHeightPx / (2.0 * tanHalf * s.legiblePx);
        l.dStartM = std::min(dLegible, 0.9 * l.dEndM);
    }
}

} // namespace loamap::prep

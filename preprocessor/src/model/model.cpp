// SPDX-License-Identifier: MIT
// The data model's members: a cell's statistics, a building's landmark, a line's summary.
#include "model/model.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace loamap::prep {

double Cell::sigma() const {
    if (sumA <= 0) return 0.0;
    const double m = mean();
    return std::sqrt(std::max(0.0, sumH2A / sumA - m * m));
}

std::int32_t Generalization::landmarkOf(std::size_t index) const {
    const auto it =
        std::lower_bound(landmarks.begin(), landmarks.end(), index,
                         [](const LandmarkInfo &l, std::size_t i) { return l.building < i; });
    return it != landmarks.end() && it->building == index ? std::int32_t(it - landmarks.begin())
                                                          : -1;
}

LineSummary summaryOf(const Road &r) {
    LineSummary s;
    const double inf = std::numeric_limits<double>::infinity();
    s.boxM = {inf, inf, -inf, -inf};
    for (const glm::dvec2 &v : r.line)
        s.boxM = {std::min(s.boxM[0], v.x), std::min(s.boxM[1], v.y), std::max(s.boxM[2], v.x),
                  std::max(s.boxM[3], v.y)};
    if (!r.line.empty()) s.pointM = 0.5 * (r.line.front() + r.line.back());
    s.vertices = std::uint32_t(r.line.size());
    return s;
}

LineSummary summaryOf(const Area &a) {
    LineSummary s;
    s.boxM = bounds(a.polygon);
    s.pointM = {0.5 * (s.boxM[0] + s.boxM[2]), 0.5 * (s.boxM[1] + s.boxM[3])};
    s.vertices = std::uint32_t(a.polygon.outer.size());
    for (const Ring &h : a.polygon.holes)
        s.holeVertices += std::uint32_t(h.size());
    return s;
}

} // namespace loamap::prep

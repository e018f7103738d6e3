// SPDX-License-Identifier: MIT
// The sea from OSM coastlines. A coastline way has the land on its left and the
// water on its right. The extent minus a thin buffer of every coastline falls into faces;
// each face is water when the points just right of the coastline segments beside it
// outnumber the points just left of them. Votes rather than one test: an extract cuts
// coastlines at arbitrary places, and a chain that ends inside the extent leaves a face with
// both sides; the majority still names it.
#include "features/sea.h"

#include "geom/clip.h"
#include "model/model.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace loamap::prep {

namespace {

constexpr double kCutHalfWidthM = 0.1; // the gap between land and sea faces
constexpr double kProbeM = 0.6;        // how far beside a segment the side probes lie
constexpr std::size_t kMaxProbes = 4000;

bool inBox(const std::array<double, 4> &b, glm::dvec2 p) {
    return p.x > b[0] && p.y > b[1] && p.x < b[2] && p.y < b[3];
}

// A point 1 m outside the nearest edge of the box, straight out from `p`.
glm::dvec2 outsideNearestEdge(const std::array<double, 4> &b, glm::dvec2 p) {
    const double d[4] = {p.x - b[0], p.y - b[1], b[2] - p.x, b[3] - p.y};
    const int e = int(std::min_element(d, d + 4) - d);
    if (e == 0) return {b[0] - 1.0, p.y};
    if (e == 1) return {p.x, b[1] - 1.0};
    if (e == 2) return {b[2] + 1.0, p.y};
    return {p.x, b[3] + 1.0};
}

// Ends of the coastline that no other piece continues, inside the box: an extract cuts its
// coastline near its edge (ways clipped at missing nodes), so each such end is joined to the
// nearest edge of the extent, letting the coast split it. Returns those joining segments.
std::vector<std::vector<glm::dvec2>> joinOpenEnds(const std::vector<std::vector<glm::dvec2>> &coast,
                                                  const std::array<double, 4> &b,
                                                  double *longestM) {
    const auto key = [](glm::dvec2 p) {
        return std::pair{std::llround(p.x * 100.0), std::llround(p.y * 100.0)};
    };
    std::map<std::pair<long long, long long>, int> balance; // +1 per start, -1 per end
    for (const auto &l : coast) {
        ++balance[key(l.front())];
        --balance[key(l.back())];
    }
    std::vector<std::vector<glm::dvec2>> joins;
    for (const auto &l : coast)
        for (glm::dvec2 p : {l.front(), l.back()}) {
            if (balance[key(p)] == 0 || !inBox(b, p)) continue;
            balance[key(p)] = 0; // once per point
            const glm::dvec2 q = outsideNearestEdge(b, p);
            *longestM = std::max(*longestM, glm::length(q - p));
            joins.push_back({p, q});
        }
    return joins;
}

} // namespace

std::vector<Polygon> seaFromCoastline(const SourceData &data, SeaStats *stats) {
    std::vector<std::vector<glm::dvec2>> coast;
    std::size_t segments = 0;
    for (const Road &r : data.roads)
        if (r.styleClass == kCoastlineStyle && r.line.size() >= 2) {
            coast.push_back(r.line);
            segments += r.line.size() - 1;
        }
    if (coast.empty()) return {};
    // A cut's sea covers its ring (the joins reach the box around it); else the extent.
    const std::vector<glm::dvec2> &ring = data.cutRingM;
    std::array<double, 4> b = data.boundsM;
    if (ring.size() == 4)
        for (const glm::dvec2 &c : ring)
            b = {std::min(b[0], c.x), std::min(b[1], c.y), std::max(b[2], c.x),
                 std::max(b[3], c.y)};
    Polygon box;
    box.outer =
        ring.size() == 4
            ? ring
            : std::vector<glm::dvec2>{{b[0], b[1]}, {b[2], b[1]}, {b[2], b[3]}, {b[0], b[3]}};
    std::vector<std::vector<glm::dvec2>> cuts = coast;
    double longestJoinM = 0.0;
    for (auto &j : joinOpenEnds(coast, b, &longestJoinM))
        cuts.push_back(std::move(j));
    if (stats) stats->longestJoinM = longestJoinM;
    const std::vector<Polygon> faces = clip::difference(
        {box}, clip::bufferLines(cuts, std::vector<double>(cuts.size(), kCutHalfWidthM)));
    if (faces.size() < 2) return {}; // the coast splits nothing inside the extent
    std::vector<long> votes(faces.size(), 0);
    const std::size_t every = std::max<std::size_t>(1, segments / kMaxProbes);
    std::size_t k = 0;
    const auto vote = [&](glm::dvec2 p, long v) {
        if (!inBox(b, p)) return;
        for (std::size_t f = 0; f < faces.size(); ++f)
            if (contains(faces[f], p)) {
                votes[f] += v;
                return;
            }
    };
    for (const auto &line : coast)
        for (std::size_t i = 0; i + 1 < line.size(); ++i) {
            if (k++ % every) continue;
            const glm::dvec2 d = line[i + 1] - line[i];
            const double len = glm::length(d);
            if (len < 4.0 * kProbeM) continue; // a probe beside a tiny segment may cross a spit
            const glm::dvec2 mid = 0.5 * (line[i] + line[i + 1]);
            const glm::dvec2 right = glm::dvec2(d.y, -d.x) / len;
            vote(mid + kProbeM * right, +1);
            vote(mid - kProbeM * right, -1);
        }
    std::vector<Polygon> sea;
    for (std::size_t f = 0; f < faces.size(); ++f) {
        if (votes[f] > 0) sea.push_back(faces[f]);
        if (stats && votes[f] == 0) ++stats->undecidedFaces;
    }
    return sea;
}

std::vector<std::uint8_t> edgeWater(const SourceData &data, std::size_t samples) {
    const auto &b = data.boundsM;
    const std::size_t perSide = std::max<std::size_t>(1, samples / 4);
    std::vector<std::pair<std::array<double, 4>, const Polygon *>> waters;
    for (const Area &a : data.areas)
        if (a.cls == AreaClass::Water) waters.emplace_back(bounds(a.polygon), &a.polygon);
    std::vector<std::uint8_t> out;
    const double inX = (b[2] - b[0]) * 1e-3, inY = (b[3] - b[1]) * 1e-3;
    for (int side = 0; side < 4; ++side)
        for (std::size_t k = 0; k < perSide; ++k) {
            const double t = (double(k) + 0.5) / double(perSide);
            const glm::dvec2 p = side == 0   ? glm::dvec2(b[0] + (b[2] - b[0]) * t, b[1] + inY)
                                 : side == 1 ? glm::dvec2(b[2] - inX, b[1] + (b[3] - b[1]) * t)
                                 : side == 2 ? glm::dvec2(b[2] - (b[2] - b[0]) * t, b[3] - inY)
                                             : glm::dvec2(b[0] + inX, b[3] - (b[3] - b[1]) * t);
            bool wet = false;
            for (const auto &[box, poly] : waters)
                if (!wet && p.x >= box[0] && p.x <= box[2] && p.y >= box[1] && p.y <= box[3])
                    wet = contains(*poly, p);
            out.push_back(wet ? 1 : 0);
        }
    return out;
}

} // namespace loamap::prep

// SPDX-License-Identifier: MIT
#include "LoaSelection.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace loamap::loa {

namespace {
constexpr float kNoEdge = std::numeric_limits<float>::infinity();
} // namespace

float contribution(const Range &r, float d) {
    if (d < r[0] || d > r[3]) return 0.0f;
    if (d < r[1]) return (d - r[0]) / std::max(r[1] - r[0], 1e-3f);
    if (d <= r[2]) return 1.0f;
    return (r[3] - d) / std::max(r[3] - r[2], 1e-3f);
}

float spanContribution(std::span<const Range> ranges, std::uint32_t first, std::uint32_t last,
                       float d) {
    float c = 0.0f;
    for (std::uint32_t i = first; i <= last && i < ranges.size(); ++i)
        c += contribution(ranges[i], d);
    return std::min(c, 1.0f);
}

std::uint32_t dominantLoa(std::span<const Range> ranges, float d) {
    std::uint32_t best = 0;
    float bestC = -1.0f;
    for (std::uint32_t i = 0; i < ranges.size(); ++i) {
        const float c = contribution(ranges[i], d);
        if (c > bestC + 1e-6f) bestC = c, best = i;
    }
    return best;
}

float featureAlpha(std::span<const Range> ranges, const FeatureSpan &f, float d, float snap,
                   TransitionMode transition) {
    const std::uint32_t dom = dominantLoa(ranges, d);
    if (f.kind != pack::FeatureKind::Building && f.kind != pack::FeatureKind::Block) {
        const bool finer = (f.flags & pack::kFeatureFlagFinerVersion) != 0;
        const bool coarser = (f.flags & pack::kFeatureFlagCoarserVersion) != 0;
        const float snapped = dom >= f.loa && dom <= f.lastLoa ? 1.0f : 0.0f;
        const std::uint32_t last = coarser ? std::uint32_t(ranges.size()) - 1 : f.lastLoa;
        const float fading = (dom < f.loa && finer) || (dom > f.lastLoa && coarser)
                                 ? 0.0f
                                 : spanContribution(ranges, finer ? 0 : f.loa, last, d);
        return glm::mix(fading, snapped, snap);
    }
    if (f.loa >= ranges.size()) return 0.0f;
    float c = contribution(ranges[f.loa], d);
    c = glm::mix(c, dom == f.loa ? 1.0f : 0.0f, snap);
    if (transition == TransitionMode::Vertical) return c > 0.0f ? 1.0f : 0.0f;
    return c;
}

float bentSnap(const Bend &b, glm::dvec2 p) {
    if (!b.active() || b.angleRad <= 0.0) return 0.0f;
    const double d = glm::dot(p - glm::dvec2(b.originEnu), glm::dvec2(b.forwardEnu));
    return float(std::clamp((d - b.s0M) / std::max(0.25 * b.radiusM * b.angleRad, 1.0), 0.0, 1.0));
}

Range rangeOf(const pack::Manifest &m, const LoaOptions &o, std::uint32_t loa) {
    if (!o.rangeOverrides.empty() && loa < o.rangeOverrides.size()) return o.rangeOverrides[loa];
    return m.loas[loa].rangeM;
}

TileDistance tileDistance(const glm::dvec3 &e, const std::array<float, 6> &b) {
    // Feature grounds lie between the box's floor and top (draped or lifted onto terrain).
    const glm::dvec3 nearest(std::clamp(e.x, double(b[0]), double(b[3])),
                             std::clamp(e.y, double(b[1]), double(b[4])),
                             std::clamp(e.z, double(std::min(b[2], b[5])), double(b[5])));
    const double far = std::hypot(std::max(std::abs(e.x - b[0]), std::abs(e.x - b[3])),
                                  std::max(std::abs(e.y - b[1]), std::abs(e.y - b[4])),
                                  std::max(std::abs(e.z - b[2]), std::abs(e.z - b[5])));
    return {glm::distance(e, nearest), far};
}

namespace {
bool boxesMeet(const std::array<float, 6> &t, const std::array<double, 4> &r) {
    return t[0] <= r[2] && t[3] >= r[0] && t[1] <= r[3] && t[4] >= r[1];
}
} // namespace

bool tileMeetsRegions(const std::array<float, 6> &t, std::span<const LensRegion> regions) {
    for (const LensRegion &r : regions)
        if (boxesMeet(t, r.boundsM)) return true;
    return false;
}

std::vector<CityTile> cityTilesInView(const pack::Manifest &m, const LoaOptions &o,
                                      const glm::dvec3 &eyeEnu, const Frustum &frustum,
                                      const Bend &bend, std::span<const LensRegion> lenses) {
    std::vector<CityTile> out;
    for (std::uint32_t i = 0; i < m.tiles.size(); ++i) {
        const pack::TileEntry &t = m.tiles[i];
        if (t.loa == pack::kTerrainLoa || t.lastLoa >= m.loas.size()) continue;
        if (!bentBoxInFrustum(frustum, t.boundsM, bend)) continue;
        const TileDistance d = tileDistance(eyeEnu, t.boundsM);
        bool meets = false;
        for (std::uint32_t k = t.loa; k <= t.lastLoa && !meets; ++k) {
            const Range r = rangeOf(m, o, k);
            meets = d.farM >= r[0] && d.nearM <= r[3];
        }
        for (const LensRegion &l : lenses)
            meets =
                meets || (l.loa >= t.loa && l.loa <= t.lastLoa && boxesMeet(t.boundsM, l.boundsM));
        if (meets) out.push_back({i, d.nearM, d.farM});
    }
    return out;
}

bool meetsBlendZone(const Range &r, double nearM, double farM) {
    const bool rising = farM >= r[0] && nearM <= r[1] && r[1] > r[0];
    const bool falling = farM >= r[2] && nearM <= r[3] && r[3] > r[2];
    return rising || falling;
}

bool spanMeetsBlendZone(const pack::Manifest &m, const LoaOptions &o, std::uint32_t first,
                        std::uint32_t last, double nearM, double farM) {
    if (first == last) return meetsBlendZone(rangeOf(m, o, first), nearM, farM);
    const Range a = rangeOf(m, o, first), b = rangeOf(m, o, last);
    return meetsBlendZone({a[0], a[1], kNoEdge, kNoEdge}, nearM, farM) ||
           meetsBlendZone({kNoEdge, kNoEdge, b[2], b[3]}, nearM, farM);
}

} // namespace loamap::loa

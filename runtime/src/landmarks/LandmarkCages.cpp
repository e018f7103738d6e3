// SPDX-License-Identifier: MIT
#include "LandmarkCages.h"

#include <algorithm>
#include <cmath>

namespace loamap {

namespace {

constexpr float kCellM = 64.0f; // the barrier grid

std::int64_t cellOf(float v) { return std::int64_t(std::floor(v / kCellM)); }

std::uint64_t key(std::int64_t x, std::int64_t y) {
    return std::uint64_t(std::uint32_t(std::int32_t(x))) << 32 | std::uint32_t(std::int32_t(y));
}

// The point of segment [a, b] nearest p.
glm::vec2 nearest(glm::vec2 p, glm::vec2 a, glm::vec2 b) {
    const glm::vec2 ab = b - a;
    const float len2 = glm::dot(ab, ab);
    const float t = len2 > 0.0f ? std::clamp(glm::dot(p - a, ab) / len2, 0.0f, 1.0f) : 0.0f;
    return a + t * ab;
}

constexpr int kPushSteps = 4;

} // namespace

LandmarkCages::LandmarkCages(const pack::RoadNetwork &n) {
    for (const pack::NetworkRoad &r : n.roads) {
        if (r.firstLoa == pack::kRoadNotDrawn) continue; // drawn nowhere: no barrier
        const float hw = kCageRoadHalfWidthM[std::min<std::size_t>(r.roadClass, 5)];
        for (std::size_t i = 1; i < r.nodes.size(); ++i) {
            if (r.nodes[i - 1] >= n.nodesM.size() || r.nodes[i] >= n.nodesM.size()) continue;
            const auto &a = n.nodesM[r.nodes[i - 1]], &b = n.nodesM[r.nodes[i]];
            add({{a[0], a[1]}, {b[0], b[1]}, hw, r.firstLoa, r.lastLoa});
        }
    }
    mRoadSegments = mSegments.size();
}

void LandmarkCages::add(const Segment &s) {
    const auto id = std::uint32_t(mSegments.size());
    mSegments.push_back(s);
    const float grow = s.halfWidthM;
    for (std::int64_t y = cellOf(std::min(s.a.y, s.b.y) - grow);
         y <= cellOf(std::max(s.a.y, s.b.y) + grow); ++y)
        for (std::int64_t x = cellOf(std::min(s.a.x, s.b.x) - grow);
             x <= cellOf(std::max(s.a.x, s.b.x) + grow); ++x)
            mGrid[key(x, y)].push_back(id);
}

void LandmarkCages::setRoute(std::span<const glm::dvec2> p) {
    // Drop the last route's segments (they follow the network's) and their grid entries.
    for (auto it = mGrid.begin(); it != mGrid.end();) {
        std::erase_if(it->second, [&](std::uint32_t id) { return id >= mRoadSegments; });
        it = it->second.empty() ? mGrid.erase(it) : std::next(it);
    }
    mSegments.resize(mRoadSegments);
    for (std::size_t i = 1; i < p.size(); ++i)
        add({glm::vec2(p[i - 1]), glm::vec2(p[i]), kCageRouteHalfWidthM, 0, kCageEveryLoa});
}

template <typename F> void LandmarkCages::near(glm::vec2 p, float reachM, F &&f) const {
    // A cell holds the segments that come within their half width of it, so each is seen in
    // the cells the reach covers; a segment in several cells is visited once (its stamp).
    if (mStamps.size() < mSegments.size()) mStamps.resize(mSegments.size(), 0);
    if (++mStamp == 0) std::fill(mStamps.begin(), mStamps.end(), 0), mStamp = 1;
    const std::uint32_t stamp = mStamp;
    for (std::int64_t y = cellOf(p.y - reachM); y <= cellOf(p.y + reachM); ++y)
        for (std::int64_t x = cellOf(p.x - reachM); x <= cellOf(p.x + reachM); ++x) {
            const auto it = mGrid.find(key(x, y));
            if (it == mGrid.end()) continue;
            for (std::uint32_t id : it->second)
                if (mStamps[id] != stamp) {
                    mStamps[id] = stamp;
                    f(mSegments[id]);
                }
        }
}

float LandmarkCages::clearance(glm::vec2 p, std::uint32_t loa, float reachM) const {
    float best = reachM;
    near(p, reachM, [&](const Segment &s) {
        if (s.lastLoa != kCageEveryLoa && (loa < s.firstLoa || loa > s.lastLoa)) return;
        best = std::min(best, glm::distance(p, nearest(p, s.a, s.b)) - s.halfWidthM);
    });
    return best;
}

glm::vec2 LandmarkCages::pushedOut(glm::vec2 home, float radius, std::uint32_t loa) const {
    glm::vec2 p = home;
    for (int step = 0; step < kPushSteps; ++step) {
        glm::vec2 push(0.0f);
        near(p, radius, [&](const Segment &s) {
            if (s.lastLoa != kCageEveryLoa && (loa < s.firstLoa || loa > s.lastLoa)) return;
            const glm::vec2 q = nearest(p, s.a, s.b);
            const float d = glm::distance(p, q), overlap = radius + s.halfWidthM - d;
            if (overlap > 0.0f && d > 1e-3f) push += (p - q) / d * overlap;
        });
        if (glm::dot(push, push) < 1e-6f) break;
        // Never farther from home than the enlarged radius.
        const glm::vec2 to = p + push - home;
        const float len = glm::length(to);
        p = home + (len > radius ? to * (radius / len) : to);
    }
    return p;
}

void LandmarkCages::confine(
    std::vector<LandmarkState> &active,
    const std::function<std::uint32_t(const LandmarkState &)> &shownLoa) const {
    for (LandmarkState &l : active) {
        if (l.scale <= 1.0f || !(l.radiusM > 0.0f)) continue;
        const std::uint32_t loa = shownLoa(l);
        // The anchor, from where it stands alone (no history, so nothing flips from frame to
        // frame): its place, or that place pushed out of the barriers where that gives more room.
        const float want = l.scale * l.radiusM;
        const glm::vec2 home = l.centreEnu, out = pushedOut(home, want, loa);
        const float roomHome = clearance(home, loa, want), roomOut = clearance(out, loa, want);
        const glm::vec2 anchor = roomOut > roomHome ? out : home;
        l.scale = std::clamp(std::max(roomHome, roomOut) / l.radiusM, 1.0f, l.scale);
        if (l.scale <= 1.0f) {
            l.offsetM = glm::vec2(0.0f); // not enlarged: not displaced
            continue;
        }
        // Where the repulsion put it, drawn back towards the anchor until it fits (the anchor
        // fits): a projection, so the displacement settles.
        const float radius = l.scale * l.radiusM;
        const glm::vec2 wanted = l.centreEnu + l.offsetM;
        float lo = 0.0f, hi = 1.0f;
        if (clearance(wanted, loa, radius) >= radius) lo = 1.0f;
        for (int i = 0; i < 10 && lo < 1.0f; ++i) {
            const float t = 0.5f * (lo + hi);
            (clearance(anchor + t * (wanted - anchor), loa, radius) >= radius ? lo : hi) = t;
        }
        l.offsetM = anchor + lo * (wanted - anchor) - l.centreEnu;
    }
}

std::function<void(std::vector<LandmarkState> &)>
LandmarkCages::confiner(glm::dvec3 eyeEnu, double groundZ,
                        std::function<std::uint32_t(float)> loaAt) const {
    return [this, eyeEnu, groundZ, loaAt](std::vector<LandmarkState> &active) {
        confine(active, [&](const LandmarkState &l) { // from its place: not its offset's
            const glm::vec2 p = l.centreEnu;
            return loaAt(float(glm::distance(eyeEnu, glm::dvec3(p.x, p.y, groundZ))));
        });
    };
}

} // namespace loamap

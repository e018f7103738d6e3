// SPDX-License-Identifier: MIT
#include <loamap/pack/EarClip.h>

#include <algorithm>
#include <map>
#include <numeric>

namespace loamap::pack {

namespace {

// Twice the signed area of (a, b, c): exact for coordinate differences below 2^31 (earClip
// checks its ring spans less; a city tile spans far less).
std::int64_t cross(const IntPoint &a, const IntPoint &b, const IntPoint &c) {
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

bool inside(const IntPoint &p, const IntPoint &a, const IntPoint &b, const IntPoint &c) {
    return cross(a, b, p) >= 0 && cross(b, c, p) >= 0 && cross(c, a, p) >= 0;
}

bool same(const IntPoint &p, const IntPoint &q) { return p[0] == q[0] && p[1] == q[1]; }

// Every point within 2^29 of the first on each axis: every cross product below is exact.
bool spansLittle(std::span<const IntPoint> points) {
    constexpr std::int64_t kSpan = std::int64_t(1) << 29;
    for (const IntPoint &p : points)
        if (p[0] - points[0][0] > kSpan || points[0][0] - p[0] > kSpan ||
            p[1] - points[0][1] > kSpan || points[0][1] - p[1] > kSpan)
            return false;
    return true;
}

int sign(std::int64_t v) { return (v > 0) - (v < 0); }

// q on the closed segment [a, b], given a, b, q collinear.
bool within(const IntPoint &a, const IntPoint &b, const IntPoint &q) {
    return std::min(a[0], b[0]) <= q[0] && q[0] <= std::max(a[0], b[0]) &&
           std::min(a[1], b[1]) <= q[1] && q[1] <= std::max(a[1], b[1]);
}

bool onSegment(const IntPoint &a, const IntPoint &b, const IntPoint &q) {
    return cross(a, b, q) == 0 && within(a, b, q);
}

// Whether the closed segments [a, b] and [c, d] meet.
bool meet(const IntPoint &a, const IntPoint &b, const IntPoint &c, const IntPoint &d) {
    const int o1 = sign(cross(a, b, c)), o2 = sign(cross(a, b, d));
    const int o3 = sign(cross(c, d, a)), o4 = sign(cross(c, d, b));
    if (o1 * o2 < 0 && o3 * o4 < 0) return true;
    return (o1 == 0 && within(a, b, c)) || (o2 == 0 && within(a, b, d)) ||
           (o3 == 0 && within(c, d, a)) || (o4 == 0 && within(c, d, b));
}

// Whether the bridge [h, v] passes the edge [c, d] only, if at all, at an end they share.
bool clearOf(const IntPoint &h, const IntPoint &v, const IntPoint &c, const IntPoint &d) {
    const bool ch = same(c, h) || same(c, v), dh = same(d, h) || same(d, v);
    if (ch && dh) return false; // the bridge is this edge
    if (ch) return !onSegment(h, v, d) && !onSegment(c, d, same(c, h) ? v : h);
    if (dh) return !onSegment(h, v, c) && !onSegment(c, d, same(d, h) ? v : h);
    return !meet(h, v, c, d);
}

// Whether the direction from a towards b leaves a into the polygon, whose inside lies left of
// the edges prev -> a -> next (outer rings counter-clockwise, holes clockwise).
bool locallyInside(const IntPoint &prev, const IntPoint &a, const IntPoint &next,
                   const IntPoint &b) {
    const IntPoint o{0, 0}, d{b[0] - a[0], b[1] - a[1]}, e1{next[0] - a[0], next[1] - a[1]},
        e2{prev[0] - a[0], prev[1] - a[1]};
    const bool turnsIn = cross(o, e1, d) > 0, turnsBack = cross(o, d, e2) > 0;
    return cross(prev, a, next) > 0 ? turnsIn && turnsBack : turnsIn || turnsBack;
}

// Ear clipping of `ring` with at most `budget` vertex tests (empty beyond: stuck or forged).
std::vector<std::uint32_t> clip(std::span<const IntPoint> ring, std::uint64_t budget) {
    const std::size_t n = ring.size();
    std::vector<std::uint32_t> prev(n), next(n), out;
    for (std::size_t i = 0; i < n; ++i)
        prev[i] = std::uint32_t((i + n - 1) % n), next[i] = std::uint32_t((i + 1) % n);
    std::size_t remaining = n, stuck = 0;
    std::uint32_t i = 0;
    while (remaining > 3) {
        const std::uint32_t a = prev[i], b = i, c = next[i];
        const std::int64_t turn = cross(ring[a], ring[b], ring[c]);
        bool ear = turn > 0;
        for (std::uint32_t k = next[c]; ear && k != a; k = next[k]) {
            if (budget-- == 0) return {};
            const IntPoint &p = ring[k];
            if (same(p, ring[a]) || same(p, ring[b]) || same(p, ring[c])) continue;
            ear = !inside(p, ring[a], ring[b], ring[c]);
        }
        if (turn == 0 || ear) {
            out.insert(out.end(), {a, b, c}); // collinear: a zero-area triangle keeps the edges
            next[a] = c, prev[c] = a;
            --remaining;
            i = c;
            stuck = 0;
            continue;
        }
        i = next[i];
        if (++stuck > remaining) return {}; // no ear left: not a simple ring
    }
    if (cross(ring[prev[i]], ring[i], ring[next[i]]) >= 0)
        out.insert(out.end(), {prev[i], i, next[i]});
    return out;
}

// Quadratic up to 1,024 vertices, then linear: a forged pack of large polygons costs the
// decoder at most about 16k vertex tests a vertex (a real 3,000-vertex block needs a tenth).
std::uint64_t budgetOf(std::size_t n) {
    return 16 * std::uint64_t(n) * std::min<std::uint64_t>(n, 1024) + 4096;
}

} // namespace

std::vector<std::uint32_t> earClip(std::span<const IntPoint> ring) {
    if (ring.size() < 3 || ring.size() > kMaxEarClipVertices || !spansLittle(ring)) return {};
    return clip(ring, budgetOf(ring.size()));
}

std::vector<std::uint32_t> earClipPolygon(std::span<const IntPoint> points,
                                          std::span<const std::uint32_t> counts) {
    std::size_t total = 0;
    for (std::uint32_t c : counts) {
        if (c < 3) return {};
        total += c;
    }
    if (counts.empty() || total != points.size() || total > kMaxEarClipVertices ||
        !spansLittle(points))
        return {};
    if (counts.size() == 1) return earClip(points);
    std::uint64_t budget = budgetOf(total);
    struct Hole {
        std::uint32_t start, count, east; // east: its vertex furthest east (then north)
    };
    std::vector<Hole> holes;
    for (std::uint32_t r = 1, at = counts[0]; r < counts.size(); at += counts[r++]) {
        Hole h{at, counts[r], at};
        for (std::uint32_t k = at; k < at + counts[r]; ++k)
            if (points[k][0] > points[h.east][0] ||
                (points[k][0] == points[h.east][0] && points[k][1] > points[h.east][1]))
                h.east = k;
        holes.push_back(h);
    }
    std::stable_sort(holes.begin(), holes.end(), [&](const Hole &a, const Hole &b) {
        return points[a.east][0] > points[b.east][0];
    });
    std::vector<std::uint32_t> ring(counts[0]); // the joined ring, as indices into points
    std::iota(ring.begin(), ring.end(), 0u);
    auto holeNext = [](const Hole &h, std::uint32_t k) {
        return k + 1 < h.start + h.count ? k + 1 : h.start;
    };
    auto holePrev = [](const Hole &h, std::uint32_t k) {
        return k > h.start ? k - 1 : h.start + h.count - 1;
    };
    for (std::size_t hi = 0; hi < holes.size(); ++hi) {
        const Hole &h = holes[hi];
        const IntPoint &hp = points[h.east];
        std::vector<std::uint32_t> order(ring.size());
        std::iota(order.begin(), order.end(), 0u);
        auto dist = [&](std::uint32_t k) {
            const std::int64_t dx = points[ring[k]][0] - hp[0], dy = points[ring[k]][1] - hp[1];
            return dx * dx + dy * dy;
        };
        std::stable_sort(order.begin(), order.end(),
                         [&](std::uint32_t a, std::uint32_t b) { return dist(a) < dist(b); });
        std::size_t found = ring.size();
        for (std::uint32_t k : order) {
            const IntPoint &vp = points[ring[k]];
            if (same(vp, hp)) continue;
            const std::size_t n = ring.size();
            if (!locallyInside(points[ring[(k + n - 1) % n]], vp, points[ring[(k + 1) % n]], hp) ||
                !locallyInside(points[holePrev(h, h.east)], hp, points[holeNext(h, h.east)], vp))
                continue;
            // Clear of every edge joined so far and of every hole still to join.
            bool clear = true, spent = false;
            auto edge = [&](const IntPoint &c, const IntPoint &d) {
                if (budget == 0) return !(spent = true);
                --budget;
                return clearOf(hp, vp, c, d);
            };
            for (std::size_t e = 0; clear && e < n; ++e)
                clear = edge(points[ring[e]], points[ring[(e + 1) % n]]);
            for (std::size_t o = hi; clear && o < holes.size(); ++o)
                for (std::uint32_t e = holes[o].start; clear && e < holes[o].start + holes[o].count;
                     ++e)
                    clear = edge(points[e], points[holeNext(holes[o], e)]);
            if (spent) return {};
            if (clear) {
                found = k;
                break;
            }
        }
        if (found == ring.size()) return {}; // the hole sees nothing
        std::vector<std::uint32_t> joined(ring.begin(), ring.begin() + std::ptrdiff_t(found) + 1);
        for (std::uint32_t k = h.east, m = 0; m < h.count; k = holeNext(h, k), ++m)
            joined.push_back(k);
        joined.push_back(h.east);
        joined.push_back(ring[found]);
        joined.insert(joined.end(), ring.begin() + std::ptrdiff_t(found) + 1, ring.end());
        ring = std::move(joined);
    }
    std::vector<IntPoint> at(ring.size());
    for (std::size_t k = 0; k < ring.size(); ++k)
        at[k] = points[ring[k]];
    std::vector<std::uint32_t> t = clip(at, budget);
    for (std::uint32_t &k : t)
        k = ring[k];
    return t;
}

bool coversPolygon(std::span<const IntPoint> points, std::span<const std::uint32_t> counts,
                   std::span<const std::uint32_t> triangles) {
    // A proof, not a heuristic: no triangle is clockwise, their boundaries add up (interior
    // edges cancel) to exactly the rings' edges, and their areas to the polygon's; then every
    // point inside is covered once and nothing outside, or in a hole, is.
    if (triangles.size() % 3 != 0) return false;
    std::size_t total = 0;
    for (std::uint32_t c : counts)
        total += c;
    if (total != points.size() || total == 0) return false;
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
    auto addEdge = [&](std::uint32_t i, std::uint32_t j) {
        if (auto it = edges.find({j, i}); it != edges.end()) {
            if (--it->second == 0) edges.erase(it);
        } else {
            edges[{i, j}]++;
        }
    };
    for (std::uint32_t t : triangles)
        if (t >= points.size()) return false;
    for (std::size_t t = 0; t < triangles.size(); t += 3)
        for (int k = 0; k < 3; ++k)
            addEdge(triangles[t + std::size_t(k)], triangles[t + std::size_t((k + 1) % 3)]);
    if (edges.size() != total) return false;
    std::int64_t area = 0, sum = 0;
    for (std::uint32_t r = 0, at = 0; r < counts.size(); at += counts[r++]) {
        for (std::uint32_t i = 0; i < counts[r]; ++i) {
            auto it = edges.find({at + i, at + (i + 1) % counts[r]});
            if (it == edges.end() || it->second != 1) return false;
        }
        for (std::uint32_t i = 1; i + 1 < counts[r]; ++i)
            area += cross(points[at], points[at + i], points[at + i + 1]);
    }
    for (std::size_t t = 0; t < triangles.size(); t += 3) {
        const std::int64_t a =
            cross(points[triangles[t]], points[triangles[t + 1]], points[triangles[t + 2]]);
        if (a < 0) return false;
        sum += a;
    }
    return area > 0 && sum == area;
}

bool coversRing(std::span<const IntPoint> ring, std::span<const std::uint32_t> triangles) {
    const std::uint32_t count[1] = {std::uint32_t(ring.size())};
    return coversPolygon(ring, count, triangles);
}

} // namespace loamap::pack

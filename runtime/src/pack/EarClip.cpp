// SPDX-License-Identifier: MIT
#include <loamap/pack/EarClip.h>

#include <map>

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

} // namespace

std::vector<std::uint32_t> earClip(std::span<const IntPoint> ring) {
    const std::size_t n = ring.size();
    if (n < 3 || n > kMaxEarClipVertices) return {};
    for (const IntPoint &p : ring)
        if (p[0] - ring[0][0] > (1 << 30) || ring[0][0] - p[0] > (1 << 30) ||
            p[1] - ring[0][1] > (1 << 30) || ring[0][1] - p[1] > (1 << 30))
            return {};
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

bool coversRing(std::span<const IntPoint> ring, std::span<const std::uint32_t> triangles) {
    // A proof, not a heuristic: no triangle is clockwise, their boundaries add up (interior
    // edges cancel) to exactly the ring's edges, and their areas to its area; then every point
    // inside is covered once and nothing outside is.
    if (triangles.size() % 3 != 0) return false;
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
    auto addEdge = [&](std::uint32_t i, std::uint32_t j) {
        if (auto it = edges.find({j, i}); it != edges.end()) {
            if (--it->second == 0) edges.erase(it);
        } else {
            edges[{i, j}]++;
        }
    };
    for (std::size_t t = 0; t < triangles.size(); t += 3)
        for (int k = 0; k < 3; ++k)
            addEdge(triangles[t + std::size_t(k)], triangles[t + std::size_t((k + 1) % 3)]);
    const std::size_t n = ring.size();
    if (edges.size() != n) return false;
    for (std::size_t i = 0; i < n; ++i) {
        auto it = edges.find({std::uint32_t(i), std::uint32_t((i + 1) % n)});
        if (it == edges.end() || it->second != 1) return false;
    }
    std::int64_t area = 0, sum = 0;
    for (std::size_t i = 1; i + 1 < ring.size(); ++i)
        area += cross(ring[0], ring[i], ring[i + 1]);
    for (std::size_t t = 0; t < triangles.size(); t += 3) {
        for (int k = 0; k < 3; ++k)
            if (triangles[t + std::size_t(k)] >= ring.size()) return false;
        const std::int64_t a =
            cross(ring[triangles[t]], ring[triangles[t + 1]], ring[triangles[t + 2]]);
        if (a < 0) return false;
        sum += a;
    }
    return area > 0 && sum == area;
}

} // namespace loamap::pack

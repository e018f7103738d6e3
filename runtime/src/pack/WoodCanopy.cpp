// SPDX-License-Identifier: MIT
#include <loamap/pack/EdgeSplit.h>
#include <loamap/pack/Prisms.h>
#include <loamap/pack/WoodCanopy.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace loamap::pack {

namespace {

constexpr int kMaxPasses = 8;
constexpr std::size_t kMaxCanopyTriangles = 20000; // per wood: a runaway input stops refining

using Edge = std::pair<std::uint32_t, std::uint32_t>;
Edge key(std::uint32_t a, std::uint32_t b) { return a < b ? Edge{a, b} : Edge{b, a}; }

struct Refiner {
    std::vector<glm::vec2> pts;
    std::map<Edge, std::pair<std::uint32_t, std::uint32_t>> boundary; // key -> directed edge
    std::map<Edge, std::uint32_t> mids;                               // this pass's midpoints
    float spacing = 5.0f;
    bool relief = true; // false: only outline edges split

    std::uint32_t midpoint(std::uint32_t a, std::uint32_t b) {
        const Edge k = key(a, b);
        if (auto it = mids.find(k); it != mids.end()) return it->second;
        // (lo + hi) / 2 in key order: the same float whichever triangle asks first.
        glm::vec2 m = 0.5f * (pts[k.first] + pts[k.second]);
        auto bit = boundary.find(k);
        if (bit != boundary.end()) {
            const auto [from, to] = bit->second;
            const glm::vec2 d = pts[to] - pts[from];
            const float len = std::sqrt(glm::dot(d, d));
            const glm::vec2 outward = glm::vec2(d.y, -d.x) / len;
            // Only the last split of an outline edge jitters (an edge of at most two spacings:
            // its halves split no more), so a point moves once, by at most a fifth spacing.
            if (len <= 2.0f * spacing)
                m += outward * (0.2f * std::min(len, spacing) * prismNoise(m.x + 0.5f, m.y));
        }
        const auto i = std::uint32_t(pts.size());
        pts.push_back(m);
        mids.emplace(k, i);
        if (bit != boundary.end()) {
            const auto [from, to] = bit->second;
            boundary.erase(bit);
            boundary.emplace(key(from, i), std::pair{from, i});
            boundary.emplace(key(i, to), std::pair{i, to});
        }
        return i;
    }

    bool longEdge(std::uint32_t a, std::uint32_t b) const {
        if (!relief && !boundary.count(key(a, b))) return false;
        const glm::vec2 d = pts[a] - pts[b];
        return glm::dot(d, d) > spacing * spacing;
    }

    // One pass; false when no edge was long. Two long edges leave a quad: cut along its
    // shorter diagonal.
    bool pass(std::vector<std::uint32_t> &tris) {
        mids.clear();
        return splitLongEdgesOnce(
            tris, [&](std::uint32_t a, std::uint32_t b) { return longEdge(a, b); },
            [&](std::uint32_t a, std::uint32_t b) { return midpoint(a, b); },
            [&](std::uint32_t a, std::uint32_t ab, std::uint32_t bc, std::uint32_t d) {
                const glm::vec2 d1 = pts[a] - pts[bc], d2 = pts[ab] - pts[d];
                return glm::dot(d1, d1) > glm::dot(d2, d2);
            });
    }
};

} // namespace

float canopySpacingM(float outerAreaM2) {
    return std::clamp(std::sqrt(std::abs(outerAreaM2)) / 12.0f, 5.0f, 50.0f);
}

void woodCanopy(const std::vector<glm::vec2> &v, const std::vector<std::uint32_t> &counts,
                const std::vector<std::uint32_t> &cap, float base, float top, WoodMesh &out,
                bool relief) {
    Refiner r;
    r.pts = v;
    r.relief = relief;
    float outerArea = 0.0f;
    if (!counts.empty())
        for (std::uint32_t i = 0; i < counts[0]; ++i) {
            const glm::vec2 p = v[i], q = v[(i + 1) % counts[0]];
            outerArea += 0.5f * (p.x * q.y - q.x * p.y);
        }
    r.spacing = canopySpacingM(outerArea);
    std::uint32_t at = 0;
    for (std::uint32_t n : counts) {
        for (std::uint32_t i = 0; i < n; ++i) {
            const std::uint32_t a = at + i, b = at + (i + 1) % n;
            if (v[a] != v[b]) r.boundary.emplace(key(a, b), std::pair{a, b});
        }
        at += n;
    }
    std::vector<std::uint32_t> tris = cap;
    for (int p = 0; p < kMaxPasses && tris.size() / 3 < kMaxCanopyTriangles / 4; ++p)
        if (!r.pass(tris)) break;

    const auto height = [&](glm::vec2 p) {
        return base + (top - base) * (0.8f + 0.4f * prismNoise(p.x, p.y));
    };
    std::vector<glm::vec3> p3(r.pts.size());
    for (std::size_t i = 0; i < r.pts.size(); ++i)
        p3[i] = glm::vec3(r.pts[i], height(r.pts[i]));
    std::vector<glm::vec3> normal(p3.size(), glm::vec3(0.0f));
    for (std::size_t t = 0; t + 2 < tris.size(); t += 3) {
        const glm::vec3 &a = p3[tris[t]], &b = p3[tris[t + 1]], &c = p3[tris[t + 2]];
        const glm::vec3 n = glm::cross(b - a, c - a); // area-weighted
        for (int k = 0; k < 3; ++k)
            normal[tris[t + k]] += n;
    }
    const auto first = std::uint32_t(out.positions.size());
    for (std::size_t i = 0; i < p3.size(); ++i) {
        const float len = std::sqrt(glm::dot(normal[i], normal[i]));
        out.positions.push_back(p3[i]);
        out.normals.push_back(len > 0.0f ? normal[i] / len : glm::vec3(0, 0, 1));
    }
    for (std::uint32_t k : tris)
        out.indices.push_back(first + k);
    for (const auto &[k, e] : r.boundary) {
        const glm::vec2 p = r.pts[e.first], q = r.pts[e.second];
        const glm::vec2 d = q - p;
        const float len = std::sqrt(glm::dot(d, d));
        const glm::vec3 n(d.y / len, -d.x / len, 0.0f);
        const auto w = std::uint32_t(out.positions.size());
        for (const glm::vec3 &c :
             {glm::vec3(p, base), glm::vec3(q, base), p3[e.second], p3[e.first]}) {
            out.positions.push_back(c);
            out.normals.push_back(n);
        }
        out.indices.insert(out.indices.end(), {w, w + 1, w + 2, w, w + 2, w + 3});
    }
}

} // namespace loamap::pack

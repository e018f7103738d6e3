// SPDX-License-Identifier: MIT
#include "codec/TileCodec.h"

#include <loamap/pack/Quality.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace loamap::pack {

namespace {

constexpr float kInf = 1e20f;

// Squared distances to the nearest set cell, in place, along one line (Felzenszwalb and
// Huttenlocher's lower envelope of parabolas).
void distance1d(std::vector<float> &f, std::size_t n, std::vector<float> &d, std::vector<int> &v,
                std::vector<float> &z) {
    auto meet = [&](int q, int p) { // where the parabolas from q and p cross
        return ((f[std::size_t(q)] + float(q) * float(q)) -
                (f[std::size_t(p)] + float(p) * float(p))) /
               (2.0f * float(q - p));
    };
    int k = 0;
    v[0] = 0, z[0] = -kInf, z[1] = kInf;
    for (int q = 1; q < int(n); ++q) {
        float s = meet(q, v[std::size_t(k)]);
        while (s <= z[std::size_t(k)]) // never past k = 0: z[0] is below any crossing
            --k, s = meet(q, v[std::size_t(k)]);
        ++k;
        v[std::size_t(k)] = q, z[std::size_t(k)] = s, z[std::size_t(k) + 1] = kInf;
    }
    k = 0;
    for (int q = 0; q < int(n); ++q) {
        while (z[std::size_t(k) + 1] < float(q))
            ++k;
        const float dq = float(q - v[std::size_t(k)]);
        d[std::size_t(q)] = dq * dq + f[std::size_t(v[std::size_t(k)])];
    }
    std::copy_n(d.begin(), n, f.begin());
}

// Squared distances (in cells) from every cell to the nearest cell of `mask`.
std::vector<float> distanceField(const std::vector<std::uint8_t> &mask, int w, int h) {
    std::vector<float> g(mask.size());
    for (std::size_t i = 0; i < mask.size(); ++i)
        g[i] = mask[i] ? 0.0f : kInf;
    const std::size_t n = std::size_t(std::max(w, h));
    std::vector<float> line(n), d(n), z(n + 1);
    std::vector<int> v(n);
    for (int x = 0; x < w; ++x) {
        for (int y = 0; y < h; ++y)
            line[std::size_t(y)] = g[std::size_t(y) * std::size_t(w) + std::size_t(x)];
        distance1d(line, std::size_t(h), d, v, z);
        for (int y = 0; y < h; ++y)
            g[std::size_t(y) * std::size_t(w) + std::size_t(x)] = line[std::size_t(y)];
    }
    for (int y = 0; y < h; ++y) {
        std::copy_n(g.begin() + std::ptrdiff_t(y) * w, w, line.begin());
        distance1d(line, std::size_t(w), d, v, z);
        std::copy_n(line.begin(), w, g.begin() + std::ptrdiff_t(y) * w);
    }
    return g;
}

float cross(glm::vec2 a, glm::vec2 b, glm::vec2 p) {
    return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

// Sets the cells whose centres a triangle covers.
void rasterize(std::span<const Triangle2> tris, glm::vec2 origin, float cell, int w, int h,
               std::vector<std::uint8_t> &mask) {
    for (const Triangle2 &t : tris) {
        const float area = cross(t[0], t[1], t[2]);
        if (area == 0.0f) continue;
        const glm::vec2 lo = glm::min(glm::min(t[0], t[1]), t[2]);
        const glm::vec2 hi = glm::max(glm::max(t[0], t[1]), t[2]);
        const int x0 = std::max(0, int(std::floor((lo.x - origin.x) / cell)));
        const int x1 = std::min(w - 1, int(std::ceil((hi.x - origin.x) / cell)));
        const int y0 = std::max(0, int(std::floor((lo.y - origin.y) / cell)));
        const int y1 = std::min(h - 1, int(std::ceil((hi.y - origin.y) / cell)));
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                const glm::vec2 p = origin + cell * glm::vec2(float(x) + 0.5f, float(y) + 0.5f);
                const float a = cross(t[0], t[1], p), b = cross(t[1], t[2], p),
                            c = cross(t[2], t[0], p);
                if (area > 0 ? (a >= 0 && b >= 0 && c >= 0) : (a <= 0 && b <= 0 && c <= 0))
                    mask[std::size_t(y) * std::size_t(w) + std::size_t(x)] = 1;
            }
    }
}

double triangleArea(const Triangle2 &t) { return 0.5 * std::abs(double(cross(t[0], t[1], t[2]))); }

} // namespace

double hausdorffM(std::span<const Triangle2> a, std::span<const Triangle2> b, int cells) {
    if (a.empty() || b.empty()) return 0.0;
    glm::vec2 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (auto tris : {a, b})
        for (const Triangle2 &t : tris)
            for (const glm::vec2 &p : t)
                lo = glm::min(lo, p), hi = glm::max(hi, p);
    const float cell = std::max(0.25f, std::max(hi.x - lo.x, hi.y - lo.y) / float(cells));
    lo -= glm::vec2(cell), hi += glm::vec2(cell);
    const int w = int(std::ceil((hi.x - lo.x) / cell)) + 1,
              h = int(std::ceil((hi.y - lo.y) / cell)) + 1;
    std::vector<std::uint8_t> ma(std::size_t(w) * std::size_t(h), 0), mb = ma;
    rasterize(a, lo, cell, w, h, ma);
    rasterize(b, lo, cell, w, h, mb);
    const std::vector<float> da = distanceField(ma, w, h), db = distanceField(mb, w, h);
    float worst = 0.0f;
    for (std::size_t i = 0; i < ma.size(); ++i) {
        if (ma[i]) worst = std::max(worst, db[i]);
        if (mb[i]) worst = std::max(worst, da[i]);
    }
    return worst >= kInf ? 0.0 : double(std::sqrt(worst) * cell);
}

Result<std::vector<LoaQuality>> measureQuality(const pack::PackReader &pack) {
    const pack::Manifest &m = pack.manifest();
    std::map<std::uint32_t, const pack::Feature *> byId;
    for (const pack::Feature &f : m.features)
        byId[f.id] = &f;
    // Every feature's roof: its triangles turned up, in plan.
    std::map<std::uint32_t, std::vector<Triangle2>> roofs;
    for (std::size_t t = 0; t < m.tiles.size(); ++t) {
        if (m.tiles[t].loa == pack::kTerrainLoa) continue;
        auto blob = pack.tileBlob(t);
        if (!blob) return tl::unexpected(blob.error());
        auto mesh = decodeTile(*blob);
        if (!mesh) return tl::unexpected(mesh.error());
        for (std::size_t k = 0; k + 2 < mesh->indices.size(); k += 3) {
            const glm::vec3 p0 = mesh->positions[mesh->indices[k]],
                            p1 = mesh->positions[mesh->indices[k + 1]],
                            p2 = mesh->positions[mesh->indices[k + 2]];
            const glm::vec3 n = glm::cross(p1 - p0, p2 - p0);
            if (!(n.z > 0.9f * glm::length(n))) continue; // walls, bottoms, slopes
            roofs[mesh->featureIds[mesh->indices[k]]].push_back(
                {glm::vec2(p0), glm::vec2(p1), glm::vec2(p2)});
        }
    }
    // Each building's block at every LOA, by its generalizes-to chain.
    std::map<std::uint32_t, std::vector<std::uint32_t>> buildingsOf; // block -> buildings
    for (const pack::Feature &f : m.features) {
        if (f.kind != pack::FeatureKind::Building) continue;
        std::uint32_t at = f.generalizesTo;
        for (std::size_t guard = 0; at != 0 && guard < m.loas.size(); ++guard) {
            const auto it = byId.find(at);
            if (it == byId.end() || it->second->kind != pack::FeatureKind::Block) break;
            buildingsOf[at].push_back(f.id);
            at = it->second->generalizesTo;
        }
    }
    std::vector<LoaQuality> out;
    for (std::uint32_t loa = 1; loa < m.loas.size(); ++loa) {
        LoaQuality q;
        q.loa = loa;
        std::vector<double> distances;
        double vBlocks = 0.0, vBuildings = 0.0;
        for (const auto &[block, buildings] : buildingsOf) {
            const pack::Feature &b = *byId.at(block);
            if (b.loa != loa || !roofs.count(block)) continue;
            std::vector<Triangle2> under;
            for (std::uint32_t id : buildings) {
                const auto it = roofs.find(id);
                if (it == roofs.end()) continue;
                under.insert(under.end(), it->second.begin(), it->second.end());
                for (const Triangle2 &t : it->second)
                    vBuildings += triangleArea(t) * double(byId.at(id)->heightM);
            }
            for (const Triangle2 &t : roofs.at(block))
                vBlocks += triangleArea(t) * double(b.heightM);
            if (under.empty()) continue;
            distances.push_back(hausdorffM(roofs.at(block), under));
        }
        q.blocks = std::uint32_t(distances.size());
        if (vBuildings > 0.0) q.volumeError = std::abs(vBlocks - vBuildings) / vBuildings;
        if (!distances.empty()) {
            double sum = 0.0;
            for (double d : distances)
                sum += d;
            q.hausdorffMeanM = sum / double(distances.size());
            std::sort(distances.begin(), distances.end());
            q.hausdorffP95M = distances[std::min(distances.size() - 1,
                                                 std::size_t(0.95 * double(distances.size())))];
        }
        out.push_back(q);
    }
    return out;
}

} // namespace loamap::pack

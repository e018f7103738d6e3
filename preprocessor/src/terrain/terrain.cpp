// SPDX-License-Identifier: MIT
#include "terrain/terrain.h"

#include "split/Split.h"
#include "split/TileSpans.h"

#include <loamap/pack/EdgeSplit.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace loamap::prep {

namespace {

// A terrain tile made (or why it failed) and its entry, as it travels to every rank; its
// bytes travel to rank 0 only (gatherTilesToWriter).
struct TerrainTile {
    bool ok = false;
    Error error;
    pack::TileEntry entry;
};
void write(wire::Writer &w, const TerrainTile &t) {
    w.pod(std::uint8_t(t.ok)), wire::write(w, t.error);
    w.pod(t.entry.level), w.pod(t.entry.x), w.pod(t.entry.y);
    w.pod(t.entry.boundsM), w.pod(t.entry.triangleCount);
}
bool read(wire::Reader &r, TerrainTile &t) {
    std::uint8_t ok = 0;
    const bool good = r.pod(ok) && wire::read(r, t.error) && r.pod(t.entry.level) &&
                      r.pod(t.entry.x) && r.pod(t.entry.y) && r.pod(t.entry.boundsM) &&
                      r.pod(t.entry.triangleCount);
    t.ok = ok != 0;
    t.entry.loa = t.entry.lastLoa = pack::kTerrainLoa;
    return good;
}

} // namespace

Result<std::uint32_t> tileTerrain(const TerrainGrid &g, std::uint32_t terrainId,
                                  std::uint32_t skirtId, const Settings &s, TileSet &out,
                                  const Split &split) {
    const int cellsMax = std::max(g.nx, g.ny) - 1;
    int levels = 1;
    while ((kTerrainTileCells << (levels - 1)) < cellsMax)
        ++levels;
    auto height = [&](int i, int j) {
        return g.at(std::clamp(i, 0, g.nx - 1), std::clamp(j, 0, g.ny - 1));
    };
    // The tiles, coarsest level first, row by row: each one job, dealt to the ranks in turn
    // (they cost alike), the bytes gathered by rank 0, which writes them.
    struct Job {
        int level, tx, ty;
    };
    std::vector<Job> jobs;
    for (int level = 0; level < levels; ++level) {
        const int span = kTerrainTileCells << (levels - 1 - level);
        const int tilesX = std::max(1, (g.nx - 1 + span - 1) / span),
                  tilesY = std::max(1, (g.ny - 1 + span - 1) / span);
        for (int ty = 0; ty < tilesY; ++ty)
            for (int tx = 0; tx < tilesX; ++tx)
                jobs.push_back({level, tx, ty});
    }
    std::vector<int> maker(jobs.size());
    for (std::size_t k = 0; k < jobs.size(); ++k)
        maker[k] = int(k % std::size_t(split.size()));
    std::vector<std::vector<std::uint8_t>> blobs(jobs.size());
    std::vector<TerrainTile> made = mapOwned<TerrainTile>(
        split, jobs.size(), [&](std::size_t k) { return maker[k]; }, resolveThreads(s.threads),
        [&](std::size_t k) {
            const int level = jobs[k].level, tx = jobs[k].tx, ty = jobs[k].ty;
            const int stride = 1 << (levels - 1 - level);
            const int span = kTerrainTileCells * stride; // nodes per tile (full-res cells)
            TerrainTile tile;
            ItemMesh m;
            m.featureId = terrainId;
            const int i0 = tx * span, j0 = ty * span;
            const int i1 = std::min(g.nx - 1, i0 + span), j1 = std::min(g.ny - 1, j0 + span);
            std::vector<int> is, js;
            for (int i = i0; i < i1; i += stride)
                is.push_back(i);
            is.push_back(i1);
            for (int j = j0; j < j1; j += stride)
                js.push_back(j);
            js.push_back(j1);
            const int w = int(is.size()), h = int(js.size());
            for (int b = 0; b < h; ++b)
                for (int a = 0; a < w; ++a) {
                    const int i = is[std::size_t(a)], j = js[std::size_t(b)];
                    const float z = g.at(i, j);
                    m.geo().positions.emplace_back(float(g.x0 + i * g.spacingM),
                                                   float(g.y0 + j * g.spacingM), z);
                    // Normal from the full-resolution grid at this LOD's spacing.
                    const float dzdx = (height(i + stride, j) - height(i - stride, j)) /
                                       float(2.0 * stride * g.spacingM);
                    const float dzdy = (height(i, j + stride) - height(i, j - stride)) /
                                       float(2.0 * stride * g.spacingM);
                    m.geo().normals.push_back(glm::normalize(glm::vec3(-dzdx, -dzdy, 1.0f)));
                }
            for (int b = 0; b + 1 < h; ++b)
                for (int a = 0; a + 1 < w; ++a) {
                    const std::uint32_t p = std::uint32_t(b * w + a), q = p + 1,
                                        r = p + std::uint32_t(w), t = r + 1;
                    if ((a + b) % 2)
                        m.geo().indices.insert(m.geo().indices.end(), {p, q, t, p, t, r});
                    else
                        m.geo().indices.insert(m.geo().indices.end(), {p, q, r, q, t, r});
                }
            // Skirts: along each border, a strip hanging 2 cells' worth below the edge.
            ItemMesh skirt;
            skirt.featureId = skirtId;
            const float depth = float(std::max(5.0, 2.0 * stride * g.spacingM * 0.25));
            auto strip = [&](std::vector<std::uint32_t> border, glm::vec3 outward) {
                for (std::size_t e = 0; e + 1 < border.size(); ++e) {
                    const glm::vec3 a = m.geo().positions[border[e]],
                                    b = m.geo().positions[border[e + 1]];
                    const auto base = std::uint32_t(skirt.geo().positions.size());
                    for (glm::vec3 v :
                         {a, b, b - glm::vec3(0, 0, depth), a - glm::vec3(0, 0, depth)}) {
                        skirt.geo().positions.push_back(v);
                        skirt.geo().normals.push_back(outward);
                    }
                    // Facing outward; the walk direction decides the winding.
                    const glm::vec3 n = glm::cross(b - a, glm::vec3(0, 0, -1));
                    if (glm::dot(n, outward) >= 0)
                        skirt.geo().indices.insert(
                            skirt.geo().indices.end(),
                            {base, base + 1, base + 2, base, base + 2, base + 3});
                    else
                        skirt.geo().indices.insert(
                            skirt.geo().indices.end(),
                            {base, base + 2, base + 1, base, base + 3, base + 2});
                }
            };
            std::vector<std::uint32_t> south, north, west, east;
            for (int a = 0; a < w; ++a)
                south.push_back(std::uint32_t(a)), north.push_back(std::uint32_t((h - 1) * w + a));
            for (int b = 0; b < h; ++b)
                west.push_back(std::uint32_t(b * w)), east.push_back(std::uint32_t(b * w + w - 1));
            strip(south, {0, -1, 0});
            strip(north, {0, 1, 0});
            strip(west, {-1, 0, 0});
            strip(east, {1, 0, 0});
            std::uint32_t tris = 0;
            auto blob = encodeGlb({&m, &skirt}, s.quantizationBits, tris, s.codec);
            if (!blob) {
                tile.error = blob.error();
                return tile;
            }
            pack::TileEntry &t = tile.entry;
            t.loa = t.lastLoa = pack::kTerrainLoa;
            t.level = std::uint32_t(level);
            t.x = std::uint32_t(tx);
            t.y = std::uint32_t(ty);
            float zmin = 1e30f, zmax = -1e30f;
            for (const auto &p : m.geo().positions)
                zmin = std::min(zmin, p.z), zmax = std::max(zmax, p.z);
            t.boundsM = {float(g.x0 + i0 * g.spacingM), float(g.y0 + j0 * g.spacingM), zmin - depth,
                         float(g.x0 + i1 * g.spacingM), float(g.y0 + j1 * g.spacingM), zmax};
            t.triangleCount = tris;
            tile.ok = true;
            blobs[k] = std::move(*blob);
            return tile;
        });
    for (const TerrainTile &t : made)
        if (!t.ok) return tl::unexpected(t.error); // on every rank alike
    gatherTilesToWriter(blobs, maker, split);
    for (std::size_t k = 0; k < jobs.size(); ++k) {
        out.entries.push_back(made[k].entry);
        out.blobs.push_back(std::move(blobs[k]));
    }
    return std::uint32_t(jobs.size());
}

namespace {

// Splits every triangle edge longer than `maxM` in plan at its midpoint, pass after pass (the
// decision is the edge's own, so neighbours agree: no cracks), so that a draped road or area
// follows the terrain between its vertices instead of tunnelling through a hill on a long
// straight edge. Stops at 8 passes or when the mesh has grown 64-fold.
void splitLongEdges(ItemMesh &m, double maxM) {
    const std::size_t limit = 64 * m.geo().indices.size();
    const float max2 = float(maxM * maxM);
    for (int pass = 0; pass < 8 && m.geo().indices.size() < limit; ++pass) {
        std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> mids;
        auto isLong = [&](std::uint32_t a, std::uint32_t b) {
            const glm::vec2 d = glm::vec2(m.geo().positions[a]) - glm::vec2(m.geo().positions[b]);
            return glm::dot(d, d) > max2;
        };
        auto mid = [&](std::uint32_t a, std::uint32_t b) {
            const auto k = a < b ? std::pair{a, b} : std::pair{b, a};
            if (auto it = mids.find(k); it != mids.end()) return it->second;
            const auto i = std::uint32_t(m.geo().positions.size());
            m.geo().positions.push_back(0.5f *
                                        (m.geo().positions[k.first] + m.geo().positions[k.second]));
            m.geo().normals.push_back(
                glm::normalize(m.geo().normals[k.first] + m.geo().normals[k.second]));
            mids.emplace(k, i);
            return i;
        };
        const auto alongABc = [](std::uint32_t, std::uint32_t, std::uint32_t, std::uint32_t) {
            return false;
        };
        if (!pack::splitLongEdgesOnce(m.geo().indices, isLong, mid, alongABc)) break;
    }
}

} // namespace

void drapeOnTerrain(Scene &sc, const TerrainGrid &g) {
    std::map<std::uint32_t, float> ground;
    for (auto &f : sc.features) {
        if (f.kind == pack::FeatureKind::Road || f.kind == pack::FeatureKind::Water ||
            f.kind == pack::FeatureKind::Green || f.kind == pack::FeatureKind::Wood ||
            f.kind == pack::FeatureKind::Terrain)
            continue;
        // The lowest ground under the footprint's bounds: nothing floats (a hillside building
        // is sunk into the slope rather than hanging over it).
        float lo = 1e30f;
        for (int k = 0; k <= 4; ++k)
            for (int l = 0; l <= 4; ++l)
                lo = std::min(lo, g.sample(f.boundsM[0] + (f.boundsM[2] - f.boundsM[0]) * k / 4.0,
                                           f.boundsM[1] + (f.boundsM[3] - f.boundsM[1]) * l / 4.0));
        ground[f.id] = lo;
        f.baseM = lo;
    }
    std::set<std::uint32_t> water;
    for (const auto &f : sc.features)
        if (f.kind == pack::FeatureKind::Water) water.insert(f.id);
    for (ItemMesh &m : sc.items) {
        if (m.isRemote()) continue; // its maker drapes it (shareItemSummaries then)
        auto it = ground.find(m.featureId);
        if (it != ground.end() && m.geo().trianglesLeftOut) {
            // Lifted as a whole: its prisms make the lifted triangles (the same float sums).
            for (PrismPart &part : m.geo().prisms)
                part.baseM += it->second, part.topM += it->second;
            ItemMesh scratch;
            m.boundsM[2] = 1e30f, m.boundsM[5] = -1e30f;
            for (const auto &p : withTriangles(m, scratch).geo().positions)
                m.boundsM[2] = std::min(m.boundsM[2], p.z),
                m.boundsM[5] = std::max(m.boundsM[5], p.z);
            continue;
        }
        putBackTriangles(m.geo()); // draped vertex by vertex
        // Draped: vertices at least every grid cell; not water, which lies flat anyway.
        if (it == ground.end() && !water.count(m.featureId)) splitLongEdges(m, g.spacingM);
        for (auto &p : m.geo().positions)
            p.z += it != ground.end() ? it->second : g.sample(p.x, p.y);
        if (it != ground.end()) {
            for (PrismPart &part : m.geo().prisms) // a constant lift keeps it a prism
                part.baseM += it->second, part.topM += it->second;
        } else {
            m.geo().prisms.clear(); // draped vertex by vertex: stored as a mesh
        }
        m.boundsM[2] = 1e30f, m.boundsM[5] = -1e30f;
        for (const auto &p : m.geo().positions)
            m.boundsM[2] = std::min(m.boundsM[2], p.z), m.boundsM[5] = std::max(m.boundsM[5], p.z);
    }
    for (auto &f : sc.features)
        if (!ground.count(f.id)) {
            // Draped features: their ground is the terrain at their centre.
            f.baseM =
                g.sample(0.5 * (f.boundsM[0] + f.boundsM[2]), 0.5 * (f.boundsM[1] + f.boundsM[3]));
        }
}

} // namespace loamap::prep

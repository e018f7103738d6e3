// SPDX-License-Identifier: MIT
#include "features/mesh.h"

#include "cgal/Cgal.h"
#include "generalize/loascale.h"
#include "geom/clip.h"
#include "split/SceneWire.h"
#include "split/Split.h"

#include <loamap/pack/Prisms.h>
#include <loamap/pack/RoadRibbon.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace loamap::prep {

const ItemGeometry ItemMesh::kNoGeometry{};

void finishBounds(ItemMesh &m) {
    const float inf = std::numeric_limits<float>::infinity();
    std::array<float, 6> b{inf, inf, inf, -inf, -inf, -inf};
    for (const glm::vec3 &p : m.geo().positions)
        for (int a = 0; a < 3; ++a)
            b[a] = std::min(b[a], p[a]), b[a + 3] = std::max(b[a + 3], p[a]);
    m.boundsM = b;
}

namespace {

void addTriangle(ItemMesh &m, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 n) {
    const auto base = static_cast<std::uint32_t>(m.geo().positions.size());
    for (glm::vec3 p : {a, b, c})
        m.geo().positions.push_back(p), m.geo().normals.push_back(n);
    for (std::uint32_t i = 0; i < 3; ++i)
        m.geo().indices.push_back(base + i);
}

void walls(ItemMesh &m, const Ring &ring, float z0, float z1) {
    // Outer rings are counter-clockwise and holes clockwise, so "right of the edge" is
    // always outside the solid: walls face out.
    for (std::size_t i = 0, n = ring.size(); i < n; ++i) {
        const glm::dvec2 p = ring[i], q = ring[(i + 1) % n];
        const glm::dvec2 d = q - p;
        const double len = glm::length(d);
        if (len < 1e-6) continue;
        const glm::vec3 normal(float(d.y / len), float(-d.x / len), 0.0f);
        const glm::vec3 a(float(p.x), float(p.y), z0), b(float(q.x), float(q.y), z0);
        const glm::vec3 c(float(q.x), float(q.y), z1), e(float(p.x), float(p.y), z1);
        const auto base = static_cast<std::uint32_t>(m.geo().positions.size());
        for (glm::vec3 v : {a, b, c, e})
            m.geo().positions.push_back(v), m.geo().normals.push_back(normal);
        for (std::uint32_t k : {0u, 1u, 2u, 0u, 2u, 3u})
            m.geo().indices.push_back(base + k);
    }
}

} // namespace

namespace {

std::vector<std::array<glm::dvec2, 3>> capOf(ItemMesh &m, const Polygon &polygon) {
    auto tris = cgal::triangulate(polygon, "feature " + std::to_string(m.featureId));
    if (!tris) {
        if (m.failedPolygons++ == 0) m.geo().failure = tris.error().message;
        return {};
    }
    return std::move(*tris);
}

// A wood's roof (the vertices from `first` above 5 m) raised to 8..12 m by pack::prismNoise.
// Roof normals stay up; the jitter makes them approximate, which reads as foliage.
void fuzzyRoof(ItemMesh &m, std::size_t first) {
    for (std::size_t i = first; i < m.geo().positions.size(); ++i) {
        glm::vec3 &v = m.geo().positions[i];
        if (v.z > 5.0f) v.z = 10.0f * (0.8f + 0.4f * pack::prismNoise(v.x, v.y));
    }
}

void addRibbon(ItemMesh &m, const PrismPart &part) {
    std::vector<glm::vec2> line;
    for (const glm::dvec2 &p : part.line.points)
        line.emplace_back(float(p.x), float(p.y));
    pack::RibbonMesh r;
    pack::roadRibbon(line, part.halfWidthM, part.toleranceM, !part.line.cutStart, !part.line.cutEnd,
                     r);
    const auto base = static_cast<std::uint32_t>(m.geo().positions.size());
    for (glm::vec2 p : r.points)
        m.geo().positions.emplace_back(p, part.topM), m.geo().normals.emplace_back(0, 0, 1);
    for (std::uint32_t k : r.indices)
        m.geo().indices.push_back(base + k);
}

void addCap(ItemMesh &m, const std::vector<std::array<glm::dvec2, 3>> &cap, float z, bool up) {
    for (const auto &t : cap) {
        const glm::vec3 a(float(t[0].x), float(t[0].y), z), b(float(t[1].x), float(t[1].y), z),
            c(float(t[2].x), float(t[2].y), z);
        if (up)
            addTriangle(m, a, b, c, glm::vec3(0, 0, 1));
        else
            addTriangle(m, a, c, b, glm::vec3(0, 0, -1));
    }
}

} // namespace

void flat(ItemMesh &m, const Polygon &polygon, float z) {
    PrismPart part;
    part.polygon = polygon, part.baseM = part.topM = z, part.flags = pack::kPrismCap;
    part.cap = capOf(m, polygon);
    addCap(m, part.cap, z, true);
    m.geo().prisms.push_back(std::move(part));
}

void ribbon(ItemMesh &m, const CutLine &line, float halfWidthM, float toleranceM, float z,
            bool outlined) {
    PrismPart part;
    part.line = line;
    part.baseM = part.topM = z;
    part.halfWidthM = halfWidthM, part.toleranceM = toleranceM;
    part.outlined = outlined;
    addRibbon(m, part);
    m.geo().prisms.push_back(std::move(part));
}

void extrude(ItemMesh &m, const Polygon &polygon, float baseM, float topM, bool withBottom) {
    PrismPart part;
    part.polygon = polygon, part.baseM = baseM, part.topM = topM;
    part.flags =
        std::uint8_t(pack::kPrismCap | pack::kPrismWalls | (withBottom ? pack::kPrismBottom : 0));
    part.cap = capOf(m, polygon);
    addCap(m, part.cap, topM, true);
    if (withBottom) addCap(m, part.cap, baseM, false);
    walls(m, polygon.outer, baseM, topM);
    for (const Ring &h : polygon.holes)
        walls(m, h, baseM, topM);
    m.geo().prisms.push_back(std::move(part));
}

// Woods: extruded to 10 m with a roof whose vertices are raised to 8..12 m by a hash of their
// position (pack::prismNoise, the function the runtime's decoder uses too).
void fuzzyWood(ItemMesh &m, const Polygon &p) {
    const std::size_t first = m.geo().positions.size();
    extrude(m, p, 0.0f, 10.0f);
    m.geo().prisms.back().flags |= pack::kPrismFuzzy;
    fuzzyRoof(m, first);
}

namespace {

// The triangles extrude, flat or fuzzyWood made of `part`, in their order.
void trianglesOf(ItemMesh &m, const PrismPart &part) {
    if (part.isLine()) return addRibbon(m, part);
    const std::size_t first = m.geo().positions.size();
    if (part.flags & pack::kPrismCap) addCap(m, part.cap, part.topM, true);
    if (part.flags & pack::kPrismBottom) addCap(m, part.cap, part.baseM, false);
    if (part.flags & pack::kPrismWalls) {
        walls(m, part.polygon.outer, part.baseM, part.topM);
        for (const Ring &h : part.polygon.holes)
            walls(m, h, part.baseM, part.topM);
    }
    if (part.flags & pack::kPrismFuzzy) fuzzyRoof(m, first);
}

// The triangles the prisms of `geo` make, in part order.
ItemMesh trianglesOfPrisms(const ItemGeometry &geo) {
    ItemMesh made;
    for (const PrismPart &part : geo.prisms)
        trianglesOf(made, part);
    return made;
}

} // namespace

void leaveOutTriangles(ItemGeometry &geo) {
    if (geo.trianglesLeftOut || geo.prisms.empty() || geo.indices.empty()) return;
    ItemMesh made = trianglesOfPrisms(geo);
    if (made.geo().positions != geo.positions || made.geo().normals != geo.normals ||
        made.geo().indices != geo.indices)
        return; // not (only) the prisms' triangles: kept
    geo.leftOutTriangles = std::uint32_t(geo.indices.size() / 3);
    geo.trianglesLeftOut = true;
    std::vector<glm::vec3>().swap(geo.positions);
    std::vector<glm::vec3>().swap(geo.normals);
    std::vector<std::uint32_t>().swap(geo.indices);
}

void putBackTriangles(ItemGeometry &geo) {
    if (!geo.trianglesLeftOut) return;
    ItemMesh made = trianglesOfPrisms(geo);
    geo.positions = std::move(made.geo().positions);
    geo.normals = std::move(made.geo().normals);
    geo.indices = std::move(made.geo().indices);
    geo.trianglesLeftOut = false;
    geo.leftOutTriangles = 0;
}

const ItemMesh &withTriangles(const ItemMesh &m, ItemMesh &scratch) {
    if (!m.geo().trianglesLeftOut) return m;
    scratch = trianglesOfPrisms(m.geo());
    scratch.featureId = m.featureId, scratch.firstLoa = m.firstLoa, scratch.lastLoa = m.lastLoa;
    scratch.casingOf = m.casingOf, scratch.boundsM = m.boundsM;
    scratch.failedPolygons = m.failedPolygons;
    return scratch;
}

ItemMesh partTriangles(const ItemMesh &m, const PrismPart &part) {
    ItemMesh out;
    trianglesOf(out, part);
    out.featureId = m.featureId, out.firstLoa = m.firstLoa, out.lastLoa = m.lastLoa;
    out.casingOf = m.casingOf, out.boundsM = m.boundsM;
    return out;
}

void shareItemSummaries(Scene &sc, const Split &split) {
    if (split.size() <= 1) return;
    // Rank 0 alone holds the other ranks' items (it plans the tiles): the summaries go there,
    // each named by its feature id (an item's own; the tables are in id order).
    std::vector<std::vector<std::uint8_t>> perRank(std::size_t(split.size()));
    if (split.rank() != 0) {
        wire::Writer w;
        for (const ItemMesh &m : sc.items) {
            w.pod(m.featureId);
            wire::writeSummary(w, m);
        }
        perRank[0] = std::move(w.bytes());
    }
    auto incoming = split.allToAll(std::move(perRank));
    if (split.rank() != 0) return;
    for (std::size_t r = 1; r < incoming.size(); ++r) {
        wire::Reader rd(incoming[r]);
        while (rd.ok() && !rd.done()) {
            std::uint32_t id = 0;
            const bool read = rd.pod(id);
            const auto it = std::lower_bound(
                sc.items.begin(), sc.items.end(), id,
                [](const ItemMesh &m, std::uint32_t x) { return m.featureId < x; });
            if (!read || it == sc.items.end() || it->featureId != id || it->remote.rank != int(r) ||
                !wire::readSummary(rd, *it, int(r)))
                throw std::runtime_error("rank " + std::to_string(r) +
                                         " sent item summaries that do not decode");
        }
        std::vector<std::uint8_t>().swap(incoming[r]); // decoded: the bytes are spare
    }
}

} // namespace loamap::prep

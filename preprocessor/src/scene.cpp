// SPDX-License-Identifier: MIT
#include "scene.h"

#include "cgal/Cgal.h"
#include "clip.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace loamap::prep {

namespace {

void finishBounds(ItemMesh &m) {
    const float inf = std::numeric_limits<float>::infinity();
    std::array<float, 6> b{inf, inf, inf, -inf, -inf, -inf};
    for (const glm::vec3 &p : m.positions)
        for (int a = 0; a < 3; ++a)
            b[a] = std::min(b[a], p[a]), b[a + 3] = std::max(b[a + 3], p[a]);
    m.boundsM = b;
}

void addTriangle(ItemMesh &m, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 n) {
    const auto base = static_cast<std::uint32_t>(m.positions.size());
    for (glm::vec3 p : {a, b, c})
        m.positions.push_back(p), m.normals.push_back(n);
    for (std::uint32_t i = 0; i < 3; ++i)
        m.indices.push_back(base + i);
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
        const auto base = static_cast<std::uint32_t>(m.positions.size());
        for (glm::vec3 v : {a, b, c, e})
            m.positions.push_back(v), m.normals.push_back(normal);
        for (std::uint32_t k : {0u, 1u, 2u, 0u, 2u, 3u})
            m.indices.push_back(base + k);
    }
}

} // namespace

void flat(ItemMesh &m, const Polygon &polygon, float z) {
    const auto tris = cgal::triangulate(polygon, "feature " + std::to_string(m.featureId));
    if (!tris) {
        if (m.failedPolygons++ == 0) m.failure = tris.error().message;
        return;
    }
    for (const auto &t : *tris)
        addTriangle(m, glm::vec3(float(t[0].x), float(t[0].y), z),
                    glm::vec3(float(t[1].x), float(t[1].y), z),
                    glm::vec3(float(t[2].x), float(t[2].y), z), glm::vec3(0, 0, 1));
}

void extrude(ItemMesh &m, const Polygon &polygon, float baseM, float topM, bool withBottom) {
    flat(m, polygon, topM);
    if (withBottom) {
        const auto tris = cgal::triangulate(polygon, "feature " + std::to_string(m.featureId));
        if (!tris) {
            if (m.failedPolygons++ == 0) m.failure = tris.error().message;
        }
        for (const auto &t : tris ? *tris : std::vector<std::array<glm::dvec2, 3>>{})
            addTriangle(m, glm::vec3(float(t[0].x), float(t[0].y), baseM),
                        glm::vec3(float(t[2].x), float(t[2].y), baseM),
                        glm::vec3(float(t[1].x), float(t[1].y), baseM), glm::vec3(0, 0, -1));
    }
    walls(m, polygon.outer, baseM, topM);
    for (const Ring &h : polygon.holes)
        walls(m, h, baseM, topM);
}

namespace {

// Deterministic hash noise in [0, 1) for the fuzzy woods (seeded by position, so output does
// not depend on run or thread order).
float noise(glm::vec2 p, std::uint32_t seed) {
    std::uint32_t h = seed ^ (std::uint32_t(std::lround(p.x * 10.0f)) * 0x9E3779B1u) ^
                      (std::uint32_t(std::lround(p.y * 10.0f)) * 0x85EBCA77u);
    h ^= h >> 15, h *= 0x2C1B3C6Du, h ^= h >> 12, h *= 0x297A2D39u, h ^= h >> 15;
    return float(h & 0xFFFFFF) / float(0x1000000);
}

// Woods: extruded to ~10 m with a roof whose vertices are jittered (2 m) by position.
void fuzzyWood(ItemMesh &m, const Polygon &p) {
    ItemMesh tmp;
    extrude(tmp, p, 0.0f, 10.0f);
    for (std::size_t i = 0; i < tmp.positions.size(); ++i) {
        glm::vec3 &v = tmp.positions[i];
        if (v.z > 5.0f) v.z = 8.0f + 4.0f * noise(glm::vec2(v.x, v.y), 0x5EEDu);
    }
    // Roof normals were up; jitter makes them approximate, which reads as foliage.
    const auto base = static_cast<std::uint32_t>(m.positions.size());
    m.positions.insert(m.positions.end(), tmp.positions.begin(), tmp.positions.end());
    m.normals.insert(m.normals.end(), tmp.normals.begin(), tmp.normals.end());
    for (auto i : tmp.indices)
        m.indices.push_back(base + i);
}

pack::Feature makeFeature(std::uint32_t id, pack::FeatureKind kind, std::size_t loa,
                          const Polygon *shape) {
    pack::Feature f;
    f.id = id;
    f.kind = kind;
    f.loa = static_cast<std::uint8_t>(loa);
    if (shape) {
        auto b = bounds(*shape);
        f.boundsM = {float(b[0]), float(b[1]), float(b[2]), float(b[3])};
    }
    return f;
}

void unionBounds(pack::Feature &f, const std::vector<Polygon> &shapes) {
    const float inf = std::numeric_limits<float>::infinity();
    std::array<float, 4> u{inf, inf, -inf, -inf};
    for (const Polygon &p : shapes) {
        auto b = bounds(p);
        u[0] = std::min(u[0], float(b[0])), u[1] = std::min(u[1], float(b[1]));
        u[2] = std::max(u[2], float(b[2])), u[3] = std::max(u[3], float(b[3]));
    }
    f.boundsM = u;
}

} // namespace

Scene buildScene(const SourceData &data, const Generalization &g, const Settings &s) {
    Scene sc;
    const std::size_t loaCount = g.cellLoas.size() + 1;
    sc.items.resize(loaCount);
    sc.loaItemCounts.assign(loaCount, 0);
    std::uint32_t nextId = 1;

    // Landmarks first: one feature each, drawn on LOA0 and on every LOA its level reaches.
    std::vector<std::uint32_t> landmarkFeature(g.landmarks.size());
    for (std::size_t i = 0; i < g.landmarks.size(); ++i) {
        const LandmarkInfo &l = g.landmarks[i];
        const Building &b = data.buildings[l.building];
        pack::Feature f = makeFeature(nextId++, pack::FeatureKind::Landmark, 0, &b.footprint);
        f.flags = pack::kFeatureFlagLandmark;
        f.landmarkIndex = static_cast<std::uint32_t>(i);
        f.lastLoa = static_cast<std::uint8_t>(std::min<std::size_t>(loaCount - 1, l.level + 1));
        f.baseM = float(b.baseM);
        f.heightM = float(b.heightM);
        landmarkFeature[i] = f.id;
        sc.features.push_back(f);
        pack::Landmark lm;
        lm.featureId = f.id;
        lm.level = l.level;
        lm.osmId = b.osmId;
        lm.name = b.name;
        lm.centroidM = {float(b.centroidM.x), float(b.centroidM.y)};
        lm.radiusM = float(l.radiusM);
        lm.heightM = float(b.heightM);
        lm.weight = float(l.weight);
        lm.dStartM = float(l.dStartM);
        lm.dEndM = float(l.dEndM);
        sc.landmarks.push_back(lm);
        ItemMesh mesh;
        mesh.featureId = f.id;
        extrude(mesh, b.footprint, float(b.baseM), float(b.heightM), b.baseM > 0.0);
        finishBounds(mesh);
        for (std::size_t loa = 0; loa < loaCount; ++loa)
            if (loa == 0 || l.level + 1 >= loa) sc.items[loa].push_back(mesh);
    }

    // LOA1..n blocks, top-down ids so a child can refer to its parent's feature.
    std::vector<std::vector<std::uint32_t>> blockFeature(g.cellLoas.size());
    for (std::size_t k = g.cellLoas.size(); k-- > 0;) {
        const LoaLevel &level = g.cellLoas[k];
        blockFeature[k].assign(level.cells.size(), 0);
        for (std::size_t c = 0; c < level.cells.size(); ++c) {
            const Cell &cell = level.cells[c];
            if (cell.shape.empty()) continue;
            pack::Feature f = makeFeature(nextId++, pack::FeatureKind::Block, k + 1, nullptr);
            f.lastLoa = static_cast<std::uint8_t>(k + 1);
            unionBounds(f, cell.shape);
            f.heightM = float(cell.mean());
            f.sigmaM = float(cell.sigma());
            f.styleClass = cell.sparse ? 1 : 0;
            if (k + 1 < g.cellLoas.size() && cell.parent != 0xFFFFFFFFu)
                f.generalizesTo = blockFeature[k + 1][cell.parent];
            blockFeature[k][c] = f.id;
            sc.features.push_back(f);
            ItemMesh mesh;
            mesh.featureId = f.id;
            for (const Polygon &p : cell.shape)
                extrude(mesh, p, 0.0f, float(cell.mean()));
            finishBounds(mesh);
            sc.items[k + 1].push_back(std::move(mesh));
            sc.loaItemCounts[k + 1]++;
        }
    }

    // LOA0: every (non-landmark) building from its own footprint.
    for (std::size_t i = 0; i < data.buildings.size(); ++i) {
        if (g.landmarkOf[i] >= 0) {
            sc.loaItemCounts[0]++;
            continue;
        }
        const Building &b = data.buildings[i];
        pack::Feature f = makeFeature(nextId++, pack::FeatureKind::Building, 0, &b.footprint);
        f.baseM = float(b.baseM);
        f.heightM = float(b.heightM);
        if (g.buildingCell[i] && !g.cellLoas.empty())
            f.generalizesTo = blockFeature[0][*g.buildingCell[i]];
        sc.features.push_back(f);
        ItemMesh mesh;
        mesh.featureId = f.id;
        extrude(mesh, b.footprint, float(b.baseM), float(b.heightM), b.baseM > 0.0);
        finishBounds(mesh);
        sc.items[0].push_back(std::move(mesh));
        sc.loaItemCounts[0]++;
    }

    // Roads: ribbons slightly above the ground; each LOA shows the roads that bound its cells.
    for (const Road &r : data.roads) {
        if (r.weight < 1) continue; // footways and service roads: not part of the abstract map
        const double w = s.halfWidthM[std::min<std::size_t>(r.styleClass, s.halfWidthM.size() - 1)];
        const auto ribbon = clip::bufferLines({r.line}, {w});
        if (ribbon.empty()) continue;
        pack::Feature f = makeFeature(nextId++, pack::FeatureKind::Road, 0, nullptr);
        unionBounds(f, ribbon);
        f.styleClass = r.styleClass;
        for (std::size_t loa = 1; loa < loaCount; ++loa)
            if (r.weight >= g.cellLoas[loa - 1].minWeight)
                f.lastLoa = static_cast<std::uint8_t>(loa);
        sc.features.push_back(f);
        ItemMesh mesh;
        mesh.featureId = f.id;
        // Higher classes draw a little higher, so junctions show the major road on top. The
        // steps are wide enough for a 24-bit depth buffer at city distances (0.06 m resolution
        // at 1 km with the camera's near plane at distance/1000).
        const float z = 0.35f + 0.06f * float(r.styleClass);
        for (const Polygon &p : ribbon)
            flat(mesh, p, z);
        finishBounds(mesh);
        // Outline (casing): a ribbon 1 m wider each side, just below the fill, darker: its own
        // feature (style class 16 + class) so the shader can colour it without vertex data.
        pack::Feature casing = f;
        casing.id = nextId++;
        casing.styleClass = static_cast<std::uint8_t>(pack::kRoadOutlineStyle + r.styleClass);
        sc.features.push_back(casing);
        ItemMesh outline;
        outline.featureId = casing.id;
        for (const Polygon &p : clip::bufferLines({r.line}, {w + 1.0}))
            flat(outline, p, z - 0.25f);
        finishBounds(outline);
        for (std::size_t loa = 0; loa < loaCount; ++loa) {
            const int minWeight = loa == 0 ? 1 : g.cellLoas[loa - 1].minWeight;
            if (r.weight >= minWeight) {
                sc.items[loa].push_back(mesh);
                if (!outline.indices.empty()) sc.items[loa].push_back(outline);
            }
        }
    }

    // Open areas: flat water and green, fuzzy extruded woods; on every LOA.
    for (const Area &a : data.areas) {
        const auto kind = a.cls == AreaClass::Water  ? pack::FeatureKind::Water
                          : a.cls == AreaClass::Wood ? pack::FeatureKind::Wood
                                                     : pack::FeatureKind::Green;
        pack::Feature f = makeFeature(nextId++, kind, 0, &a.polygon);
        f.styleClass = static_cast<std::uint8_t>(a.cls);
        f.lastLoa = static_cast<std::uint8_t>(loaCount - 1);
        ItemMesh mesh;
        mesh.featureId = f.id;
        if (a.cls == AreaClass::Wood)
            fuzzyWood(mesh, a.polygon);
        else
            flat(mesh, a.polygon, a.cls == AreaClass::Water ? 0.05f : 0.1f);
        if (mesh.indices.empty()) continue;
        if (a.cls == AreaClass::Wood) f.heightM = 12.0f;
        sc.features.push_back(f);
        finishBounds(mesh);
        for (std::size_t loa = 0; loa < loaCount; ++loa)
            sc.items[loa].push_back(mesh);
    }

    std::sort(sc.features.begin(), sc.features.end(),
              [](const auto &x, const auto &y) { return x.id < y.id; });
    // Faces CGAL could not triangulate: counted once per feature (items repeat across LOAs).
    std::set<std::uint32_t> failed;
    for (const auto &loaItems : sc.items)
        for (const ItemMesh &m : loaItems)
            if (m.failedPolygons > 0 && failed.insert(m.featureId).second) {
                sc.failedPolygons += m.failedPolygons;
                if (sc.warnings.size() < 5) sc.warnings.push_back(m.failure);
            }
    return sc;
}

} // namespace loamap::prep

// SPDX-License-Identifier: MIT
#include "scene.h"

#include "abstraction.h"
#include "cgal/Cgal.h"
#include "clip.h"

#include <loamap/pack/Prisms.h>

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

namespace {

std::vector<std::array<glm::dvec2, 3>> capOf(ItemMesh &m, const Polygon &polygon) {
    auto tris = cgal::triangulate(polygon, "feature " + std::to_string(m.featureId));
    if (!tris) {
        if (m.failedPolygons++ == 0) m.failure = tris.error().message;
        return {};
    }
    return std::move(*tris);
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
    PrismPart part{polygon, z, z, pack::kPrismCap, capOf(m, polygon)};
    addCap(m, part.cap, z, true);
    m.prisms.push_back(std::move(part));
}

void extrude(ItemMesh &m, const Polygon &polygon, float baseM, float topM, bool withBottom) {
    PrismPart part{
        polygon, baseM, topM,
        std::uint8_t(pack::kPrismCap | pack::kPrismWalls | (withBottom ? pack::kPrismBottom : 0)),
        capOf(m, polygon)};
    addCap(m, part.cap, topM, true);
    if (withBottom) addCap(m, part.cap, baseM, false);
    walls(m, polygon.outer, baseM, topM);
    for (const Ring &h : polygon.holes)
        walls(m, h, baseM, topM);
    m.prisms.push_back(std::move(part));
}

namespace {

// Woods: extruded to 10 m with a roof whose vertices are raised to 8..12 m by a hash of their
// position (pack::prismNoise, the function the runtime's decoder uses too).
void fuzzyWood(ItemMesh &m, const Polygon &p) {
    const std::size_t first = m.positions.size();
    extrude(m, p, 0.0f, 10.0f);
    m.prisms.back().flags |= pack::kPrismFuzzy;
    for (std::size_t i = first; i < m.positions.size(); ++i) {
        glm::vec3 &v = m.positions[i];
        if (v.z > 5.0f) v.z = 10.0f * (0.8f + 0.4f * pack::prismNoise(v.x, v.y));
    }
    // Roof normals stay up; the jitter makes them approximate, which reads as foliage.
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
    if (shapes.empty()) return;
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

namespace {

ItemMesh itemFor(std::uint32_t id, std::size_t first, std::size_t last) {
    ItemMesh m;
    m.featureId = id;
    m.firstLoa = static_cast<std::uint8_t>(first);
    m.lastLoa = static_cast<std::uint8_t>(last);
    return m;
}

} // namespace

Scene buildScene(const SourceData &data, const Generalization &g, const Settings &s) {
    Scene sc;
    const std::size_t loaCount = g.cellLoas.size() + 1;
    sc.loaCount = loaCount;
    sc.scale = g.scale;
    sc.loaItemCounts.assign(loaCount, 0);
    std::uint32_t nextId = 1;
    auto emit = [&](ItemMesh &&m) {
        finishBounds(m);
        if (!m.indices.empty() || !m.prisms.empty()) sc.items.push_back(std::move(m));
    };

    // Landmarks first: one feature each, stored once for LOA0 and every LOA until its d_end.
    for (std::size_t i = 0; i < g.landmarks.size(); ++i) {
        const LandmarkInfo &l = g.landmarks[i];
        const Building &b = data.buildings[l.building];
        pack::Feature f = makeFeature(nextId++, pack::FeatureKind::Landmark, 0, &b.footprint);
        f.flags = pack::kFeatureFlagLandmark;
        f.landmarkIndex = static_cast<std::uint32_t>(i);
        f.lastLoa = static_cast<std::uint8_t>(std::min<std::size_t>(loaCount - 1, l.lastLoa));
        f.baseM = float(b.baseM);
        f.heightM = float(b.heightM);
        f.osmId = b.osmId;
        f.name = b.name;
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
        ItemMesh mesh = itemFor(f.id, 0, f.lastLoa);
        extrude(mesh, b.footprint, float(b.baseM), float(b.heightM), b.baseM > 0.0);
        emit(std::move(mesh));
    }

    // LOA1..n blocks, top-down ids so a child can refer to its parent's feature; each block's
    // outline simplified to its LOA's tolerance.
    std::vector<std::vector<std::uint32_t>> blockFeature(g.cellLoas.size());
    for (std::size_t k = g.cellLoas.size(); k-- > 0;) {
        const LoaLevel &level = g.cellLoas[k];
        const double tol = toleranceOf(g.scale, k + 1, s);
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
            std::vector<Polygon> shape = clip::simplify(cell.shape, tol);
            if (shape.empty()) shape = cell.shape;
            ItemMesh mesh = itemFor(f.id, k + 1, k + 1);
            for (const Polygon &p : shape)
                extrude(mesh, p, 0.0f, float(cell.mean()));
            emit(std::move(mesh));
            sc.loaItemCounts[k + 1]++;
        }
    }

    // LOA0: every (non-landmark) building from its own footprint, in spatial order.
    for (const std::size_t i : spatialOrder(data.buildings, data.boundsM,
                                            [](const Building &b) { return b.centroidM; })) {
        sc.loaItemCounts[0]++;
        if (g.landmarkOf[i] >= 0) continue;
        const Building &b = data.buildings[i];
        pack::Feature f = makeFeature(nextId++, pack::FeatureKind::Building, 0, &b.footprint);
        f.baseM = float(b.baseM);
        f.heightM = float(b.heightM);
        f.osmId = b.osmId;
        f.name = b.name;
        if (g.buildingCell[i] && !g.cellLoas.empty())
            f.generalizesTo = blockFeature[0][*g.buildingCell[i]];
        sc.features.push_back(f);
        ItemMesh mesh = itemFor(f.id, 0, 0);
        extrude(mesh, b.footprint, float(b.baseM), float(b.heightM), b.baseM > 0.0);
        emit(std::move(mesh));
    }

    // Roads: ribbons slightly above the ground, on the LOAs whose cells they bound; centre line
    // simplified and joins rounded to each LOA's tolerance, a new version only where that
    // saves vertices.
    for (const std::size_t ri : spatialOrder(data.roads, data.boundsM, [](const Road &r) {
             return r.line.empty() ? glm::dvec2(0.0) : 0.5 * (r.line.front() + r.line.back());
         })) {
        const Road &r = data.roads[ri];
        if (r.weight < 1 || !r.drawn)
            continue; // footways and service roads: not part of the abstract map
        const double w = s.halfWidthM[std::min<std::size_t>(r.styleClass, s.halfWidthM.size() - 1)];
        std::size_t last = 0;
        for (std::size_t loa = 1; loa < loaCount; ++loa)
            if (r.weight >= g.cellLoas[loa - 1].minWeight) last = loa;
        std::vector<Version> versions;
        for (std::size_t k = 0; k <= last; ++k) {
            const double tol = toleranceOf(g.scale, k, s);
            auto fill = clipToExtent(clip::bufferLines({simplifyLine(r.line, tol)}, {w}, tol),
                                     data.boundsM);
            if (fill.empty()) break;
            addVersion(versions, k, std::move(fill));
        }
        // Higher classes draw a little higher, so junctions show the major road on top. The
        // steps are wide enough for a 24-bit depth buffer at city distances (0.06 m resolution
        // at 1 km with the camera's near plane at distance/1000).
        const float z = 0.35f + 0.06f * float(r.styleClass);
        for (const Version &v : versions) {
            pack::Feature f = makeFeature(nextId++, pack::FeatureKind::Road, v.first, nullptr);
            f.flags = versionFlags(versions, v);
            unionBounds(f, v.shape);
            f.styleClass = r.styleClass;
            f.lastLoa = static_cast<std::uint8_t>(v.last);
            f.osmId = r.osmId;
            f.name = r.name;
            sc.features.push_back(f);
            ItemMesh mesh = itemFor(f.id, v.first, v.last);
            for (const Polygon &p : v.shape)
                flat(mesh, p, z);
            for (PrismPart &part : mesh.prisms)
                part.outlined = true;
            finishBounds(mesh);
            for (int a = 0; a < 2; ++a) // the derived casing reaches 1 m further
                mesh.boundsM[a] -= pack::kPrismOutlineWidthM,
                    mesh.boundsM[a + 3] += pack::kPrismOutlineWidthM;
            if (!mesh.indices.empty()) sc.items.push_back(std::move(mesh));
            // Outline (casing): a ribbon 1 m wider each side, just below the fill, darker: its
            // own feature (style class 16 + class) so the shader colours it without vertex data.
            pack::Feature casing = f;
            casing.id = nextId++;
            casing.styleClass = static_cast<std::uint8_t>(pack::kRoadOutlineStyle + r.styleClass);
            sc.features.push_back(casing);
            const double tol = toleranceOf(g.scale, v.first, s);
            ItemMesh outline = itemFor(casing.id, v.first, v.last);
            outline.casingOf = f.id;
            for (const Polygon &p : clipToExtent(
                     clip::bufferLines({simplifyLine(r.line, tol)}, {w + 1.0}, tol), data.boundsM))
                flat(outline, p, z - pack::kPrismOutlineDropM);
            emit(std::move(outline));
        }
    }

    // Open areas: flat water and green, woods as fuzzy volumes while they read as such; clipped
    // to the extent, simplified per LOA, small ones leave the coarser LOAs. Water (lakes,
    // rivers, the sea) is cut out of woods (thesis 3.8.2): no tree stands in it.
    std::vector<std::pair<std::array<double, 4>, const Polygon *>> waters;
    for (const Area &a : data.areas)
        if (a.cls == AreaClass::Water) waters.emplace_back(bounds(a.polygon), &a.polygon);
    const auto withoutWater = [&](std::vector<Polygon> wood) {
        std::vector<Polygon> cut;
        for (const Polygon &p : wood) {
            const auto b = bounds(p);
            for (const auto &[wb, w] : waters)
                if (wb[0] < b[2] && wb[2] > b[0] && wb[1] < b[3] && wb[3] > b[1]) cut.push_back(*w);
        }
        return cut.empty() ? wood : clip::difference(wood, cut);
    };
    for (const std::size_t ai : spatialOrder(data.areas, data.boundsM, [](const Area &x) {
             return boxCentre(bounds(x.polygon));
         })) {
        const Area &a = data.areas[ai];
        const auto kind = a.cls == AreaClass::Water  ? pack::FeatureKind::Water
                          : a.cls == AreaClass::Wood ? pack::FeatureKind::Wood
                                                     : pack::FeatureKind::Green;
        std::vector<Polygon> clipped = clipToExtent({a.polygon}, data.boundsM);
        if (a.cls == AreaClass::Wood) clipped = withoutWater(std::move(clipped));
        std::vector<Version> versions;
        for (std::size_t k = 0; k < loaCount && !clipped.empty(); ++k) {
            const double tol = toleranceOf(g.scale, k, s),
                         px = pixelSizeM(loaRange(g.scale, k)[0], s);
            std::vector<Polygon> shape = k == 0 ? clipped : clip::simplify(clipped, tol);
            if (k > 0)
                std::erase_if(shape,
                              [&](const Polygon &p) { return area(p) < kMinAreaPx2 * px * px; });
            if (shape.empty()) break;
            const bool fuzzy = a.cls == AreaClass::Wood && kWoodHeightM >= kFuzzyMinPx * px;
            addVersion(versions, k, std::move(shape), fuzzy);
        }
        for (const Version &v : versions) {
            pack::Feature f = makeFeature(nextId++, kind, v.first, nullptr);
            f.flags = versionFlags(versions, v);
            unionBounds(f, v.shape);
            f.styleClass = static_cast<std::uint8_t>(a.cls);
            f.lastLoa = static_cast<std::uint8_t>(v.last);
            f.osmId = a.osmId;
            f.name = a.name;
            ItemMesh mesh = itemFor(f.id, v.first, v.last);
            for (const Polygon &p : v.shape)
                if (v.fuzzy)
                    fuzzyWood(mesh, p);
                else
                    flat(mesh, p, a.cls == AreaClass::Water ? 0.05f : 0.1f);
            if (mesh.indices.empty()) continue;
            if (v.fuzzy) f.heightM = 12.0f;
            sc.features.push_back(f);
            emit(std::move(mesh));
        }
    }

    std::sort(sc.features.begin(), sc.features.end(),
              [](const auto &x, const auto &y) { return x.id < y.id; });
    // Faces CGAL could not triangulate (each item is stored once).
    for (const ItemMesh &m : sc.items)
        if (m.failedPolygons > 0) {
            sc.failedPolygons += m.failedPolygons;
            if (sc.warnings.size() < 5) sc.warnings.push_back(m.failure);
        }
    return sc;
}

} // namespace loamap::prep

// SPDX-License-Identifier: MIT
// The feature table and each feature's geometry. Two passes: the geometry of every feature
// (extrusions, CGAL caps, road buffers per LOA) is a pure function of one source object, made
// concurrently, each on the rank that owns the object's shard (split/Split.h); ids, cross
// references and counts are then handed out in one ordered pass, so they never depend on who
// made what.
#include "abstraction.h"
#include "clip.h"
#include "scene.h"
#include "split/SceneWire.h"
#include "split/Split.h"

#include <algorithm>
#include <limits>

namespace loamap::prep {

namespace {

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

std::array<float, 4> unionBounds(const std::vector<Polygon> &shapes) {
    const float inf = std::numeric_limits<float>::infinity();
    std::array<float, 4> u{inf, inf, -inf, -inf};
    for (const Polygon &p : shapes) {
        auto b = bounds(p);
        u[0] = std::min(u[0], float(b[0])), u[1] = std::min(u[1], float(b[1]));
        u[2] = std::max(u[2], float(b[2])), u[3] = std::max(u[3], float(b[3]));
    }
    return u;
}

// The geometry of one feature, before it has an id. Other ranks receive its summary only.
struct Piece {
    std::array<float, 4> boundsM{};
    std::uint8_t first = 0, last = 0, flags = 0;
    bool fuzzy = false;
    ItemMesh mesh;
    ItemMesh casing; ///< roads: the outline ribbon
};

void write(wire::Writer &w, const std::vector<Piece> &pieces) {
    w.pod(std::uint64_t(pieces.size()));
    for (const Piece &p : pieces) {
        w.pod(p.boundsM), w.pod(p.first), w.pod(p.last), w.pod(p.flags);
        w.pod(std::uint8_t(p.fuzzy));
        // The geometry stays with its maker, which encodes or sends it at the tile stage.
        wire::writeSummary(w, p.mesh);
        wire::writeSummary(w, p.casing);
    }
}
bool read(wire::Reader &r, std::vector<Piece> &pieces) {
    std::uint64_t n = 0;
    if (!r.pod(n) || n > (1u << 20)) return false;
    pieces.resize(n);
    for (Piece &p : pieces) {
        std::uint8_t fuzzy = 0;
        if (!r.pod(p.boundsM) || !r.pod(p.first) || !r.pod(p.last) || !r.pod(p.flags) ||
            !r.pod(fuzzy) || !wire::readSummary(r, p.mesh, 0) || !wire::readSummary(r, p.casing, 0))
            return false;
        p.fuzzy = fuzzy != 0;
    }
    return true;
}

// One source object whose geometry is one job.
struct Job {
    enum class Kind : std::uint8_t { Landmark, Block, Building, Road, Area } kind;
    std::size_t index = 0; ///< into landmarks, buildings, roads or areas; the cell for blocks
    std::size_t level = 0; ///< blocks: the cell LOA (LOA k + 1)
    glm::dvec2 at{0.0};    ///< the point whose shard owns the job
};

Piece one(ItemMesh &&mesh) {
    finishBounds(mesh);
    Piece p;
    p.mesh = std::move(mesh);
    return p;
}

// A version's piece before its geometry: bounds, version flags, LOA span.
Piece pieceOf(const std::vector<Version> &versions, const Version &v) {
    Piece p;
    p.boundsM = unionBounds(v.shape);
    p.flags = versionFlags(versions, v);
    p.first = std::uint8_t(v.first), p.last = std::uint8_t(v.last);
    p.fuzzy = v.fuzzy;
    return p;
}

// Roads: ribbons slightly above the ground, on the LOAs whose cells they bound; centre line
// simplified and joins rounded to each LOA's tolerance, a new version only where that saves
// vertices.
std::vector<Piece> roadPieces(const Road &r, const Generalization &g, const SourceData &data,
                              const Settings &s, std::size_t loaCount) {
    const double w = s.halfWidthM[std::min<std::size_t>(r.styleClass, s.halfWidthM.size() - 1)];
    std::size_t last = 0;
    for (std::size_t loa = 1; loa < loaCount; ++loa)
        if (r.weight >= g.cellLoas[loa - 1].minWeight) last = loa;
    std::vector<Version> versions;
    for (std::size_t k = 0; k <= last; ++k) {
        const double tol = toleranceOf(g.scale, k, s);
        auto fill =
            clipToExtent(clip::bufferLines({simplifyLine(r.line, tol)}, {w}, tol), data.boundsM);
        if (fill.empty()) break;
        addVersion(versions, k, std::move(fill));
    }
    // Higher classes draw a little higher, so junctions show the major road on top. The steps
    // are wide enough for a 24-bit depth buffer at city distances (0.06 m resolution at 1 km
    // with the camera's near plane at distance/1000).
    const float z = 0.35f + 0.06f * float(r.styleClass);
    std::vector<Piece> out;
    for (const Version &v : versions) {
        Piece p = pieceOf(versions, v);
        for (const Polygon &poly : v.shape)
            flat(p.mesh, poly, z);
        for (PrismPart &part : p.mesh.prisms)
            part.outlined = true;
        finishBounds(p.mesh);
        for (int a = 0; a < 2; ++a) // the derived casing reaches 1 m further
            p.mesh.boundsM[a] -= pack::kPrismOutlineWidthM,
                p.mesh.boundsM[a + 3] += pack::kPrismOutlineWidthM;
        // Outline (casing): a ribbon 1 m wider each side, just below the fill, darker: its own
        // feature (style class 16 + class) so the shader colours it without vertex data.
        const double tol = toleranceOf(g.scale, v.first, s);
        for (const Polygon &poly : clipToExtent(
                 clip::bufferLines({simplifyLine(r.line, tol)}, {w + 1.0}, tol), data.boundsM))
            flat(p.casing, poly, z - pack::kPrismOutlineDropM);
        finishBounds(p.casing);
        out.push_back(std::move(p));
    }
    return out;
}

// Open areas: flat water and green, woods as fuzzy volumes while they read as such; clipped to
// the extent, simplified per LOA, small ones leave the coarser LOAs. Water (lakes, rivers, the
// sea) is cut out of woods (thesis 3.8.2): no tree stands in it.
std::vector<Piece>
areaPieces(const Area &a, const Generalization &g, const SourceData &data, const Settings &s,
           std::size_t loaCount,
           const std::vector<std::pair<std::array<double, 4>, const Polygon *>> &waters) {
    std::vector<Polygon> clipped = clipToExtent({a.polygon}, data.boundsM);
    if (a.cls == AreaClass::Wood) {
        std::vector<Polygon> cut;
        for (const Polygon &p : clipped) {
            const auto b = bounds(p);
            for (const auto &[wb, w] : waters)
                if (wb[0] < b[2] && wb[2] > b[0] && wb[1] < b[3] && wb[3] > b[1]) cut.push_back(*w);
        }
        if (!cut.empty()) clipped = clip::difference(clipped, cut);
    }
    std::vector<Version> versions;
    for (std::size_t k = 0; k < loaCount && !clipped.empty(); ++k) {
        const double tol = toleranceOf(g.scale, k, s), px = pixelSizeM(loaRange(g.scale, k)[0], s);
        std::vector<Polygon> shape = k == 0 ? clipped : clip::simplify(clipped, tol);
        if (k > 0)
            std::erase_if(shape, [&](const Polygon &p) { return area(p) < kMinAreaPx2 * px * px; });
        if (shape.empty()) break;
        const bool fuzzy = a.cls == AreaClass::Wood && kWoodHeightM >= kFuzzyMinPx * px;
        addVersion(versions, k, std::move(shape), fuzzy);
    }
    std::vector<Piece> out;
    for (const Version &v : versions) {
        Piece p = pieceOf(versions, v);
        for (const Polygon &poly : v.shape)
            if (v.fuzzy)
                fuzzyWood(p.mesh, poly);
            else
                flat(p.mesh, poly, a.cls == AreaClass::Water ? 0.05f : 0.1f);
        finishBounds(p.mesh);
        out.push_back(std::move(p));
    }
    return out;
}

// A building from a 3D city model drawn as its own mesh (--model-geometry) instead of its
// extruded footprint.
bool keepsModelMesh(const Building &b, bool landmark, const Settings &s) {
    using G = Settings::ModelGeometry;
    return b.mesh && (s.modelGeometry == G::All || (landmark && s.modelGeometry == G::Landmarks));
}

// Where a building's feature comes from (the FSRC section).
void setSource(pack::Feature &f, const Building &b, bool landmark, const Settings &s) {
    f.source = b.source;
    f.lodTenths = b.lodTenths;
    f.modelMesh = keepsModelMesh(b, landmark, s);
}

void place(ItemMesh &m, std::uint32_t id, std::size_t first, std::size_t last) {
    m.featureId = id;
    m.firstLoa = static_cast<std::uint8_t>(first);
    m.lastLoa = static_cast<std::uint8_t>(last);
}

} // namespace

Scene buildScene(const SourceData &data, const Generalization &g, const Settings &s) {
    return buildScene(data, g, s, Split::local());
}

Scene buildScene(const SourceData &data, const Generalization &g, const Settings &s,
                 const Split &split) {
    Scene sc;
    const std::size_t loaCount = g.cellLoas.size() + 1;
    sc.loaCount = loaCount;
    sc.scale = g.scale;
    sc.loaItemCounts.assign(loaCount, 0);

    // The jobs in id order: landmarks, blocks top-down (a child refers to its parent's
    // feature), buildings, roads and areas in spatial order.
    std::vector<Job> jobs;
    for (std::size_t i = 0; i < g.landmarks.size(); ++i)
        jobs.push_back(
            {Job::Kind::Landmark, i, 0, data.buildings[g.landmarks[i].building].centroidM});
    for (std::size_t k = g.cellLoas.size(); k-- > 0;)
        for (std::size_t c = 0; c < g.cellLoas[k].cells.size(); ++c)
            if (const Cell &cell = g.cellLoas[k].cells[c]; !cell.shape.empty()) {
                const auto b = unionBounds(cell.shape);
                jobs.push_back(
                    {Job::Kind::Block, c, k, {0.5 * (b[0] + b[2]), 0.5 * (b[1] + b[3])}});
            }
    for (const std::size_t i :
         spatialOrder(data.buildings, data.boundsM, [](const Building &b) { return b.centroidM; }))
        jobs.push_back({Job::Kind::Building, i, 0, data.buildings[i].centroidM});
    const auto roadMiddle = [](const Road &r) {
        return r.line.empty() ? glm::dvec2(0.0) : 0.5 * (r.line.front() + r.line.back());
    };
    for (const std::size_t ri : spatialOrder(data.roads, data.boundsM, roadMiddle)) {
        const Road &r = data.roads[ri];
        if (r.weight < 1 || !r.drawn) continue; // footways, service roads: not on the map
        jobs.push_back({Job::Kind::Road, ri, 0, roadMiddle(r)});
    }
    for (const std::size_t ai : spatialOrder(
             data.areas, data.boundsM, [](const Area &x) { return boxCentre(bounds(x.polygon)); }))
        jobs.push_back({Job::Kind::Area, ai, 0, boxCentre(bounds(data.areas[ai].polygon))});

    std::vector<std::pair<std::array<double, 4>, const Polygon *>> waters;
    for (const Area &a : data.areas)
        if (a.cls == AreaClass::Water) waters.emplace_back(bounds(a.polygon), &a.polygon);

    const ShardGrid shards(data, split.size());
    std::vector<std::vector<Piece>> pieces = mapOwned<std::vector<Piece>>(
        split, jobs.size(), [&](std::size_t j) { return shards.ownerOfPoint(jobs[j].at); },
        resolveThreads(s.threads),
        [&](std::size_t j) -> std::vector<Piece> {
            const Job &job = jobs[j];
            ItemMesh mesh;
            switch (job.kind) {
            case Job::Kind::Landmark:
            case Job::Kind::Building: {
                const Building &b =
                    data.buildings[job.kind == Job::Kind::Landmark ? g.landmarks[job.index].building
                                                                   : job.index];
                if (job.kind == Job::Kind::Building && g.landmarkOf[job.index] >= 0) return {};
                if (keepsModelMesh(b, job.kind == Job::Kind::Landmark, s)) {
                    mesh.positions = b.mesh->positions;
                    mesh.normals = b.mesh->normals;
                    mesh.indices = b.mesh->indices;
                    for (glm::vec3 &p : mesh.positions)
                        p.z += float(b.baseM);
                } else {
                    extrude(mesh, b.footprint, float(b.baseM), float(b.heightM), b.baseM > 0.0);
                }
                return {one(std::move(mesh))};
            }
            case Job::Kind::Block: {
                // Each block's outline simplified to its LOA's tolerance.
                const Cell &cell = g.cellLoas[job.level].cells[job.index];
                std::vector<Polygon> shape =
                    clip::simplify(cell.shape, toleranceOf(g.scale, job.level + 1, s));
                if (shape.empty()) shape = cell.shape;
                for (const Polygon &p : shape)
                    extrude(mesh, p, 0.0f, float(cell.mean()));
                return {one(std::move(mesh))};
            }
            case Job::Kind::Road:
                return roadPieces(data.roads[job.index], g, data, s, loaCount);
            case Job::Kind::Area:
                return areaPieces(data.areas[job.index], g, data, s, loaCount, waters);
            }
            return {};
        });

    for (std::size_t j = 0; j < jobs.size(); ++j)
        if (const int maker = shards.ownerOfPoint(jobs[j].at); maker != split.rank())
            for (Piece &p : pieces[j])
                p.mesh.remote.rank = p.casing.remote.rank = maker;

    // Ids, references and counts, in job order. Blocks come from the buildings' source (when
    // they all share one).
    std::uint8_t blockSource = pack::kFeatureSourceOsm;
    if (!data.buildings.empty() &&
        std::all_of(data.buildings.begin(), data.buildings.end(),
                    [&](const Building &b) { return b.source == data.buildings[0].source; }))
        blockSource = data.buildings[0].source;
    std::uint32_t nextId = 1;
    auto emit = [&](ItemMesh &&m) {
        if (m.hasIndices() || m.hasPrisms()) sc.items.push_back(std::move(m));
    };
    std::vector<std::vector<std::uint32_t>> blockFeature(g.cellLoas.size());
    for (std::size_t k = 0; k < g.cellLoas.size(); ++k)
        blockFeature[k].assign(g.cellLoas[k].cells.size(), 0);
    for (std::size_t j = 0; j < jobs.size(); ++j) {
        const Job &job = jobs[j];
        switch (job.kind) {
        case Job::Kind::Landmark: {
            // One feature each, stored once for LOA0 and every LOA until its d_end.
            const LandmarkInfo &l = g.landmarks[job.index];
            const Building &b = data.buildings[l.building];
            pack::Feature f = makeFeature(nextId++, pack::FeatureKind::Landmark, 0, &b.footprint);
            f.flags = pack::kFeatureFlagLandmark;
            f.landmarkIndex = static_cast<std::uint32_t>(job.index);
            f.lastLoa = static_cast<std::uint8_t>(std::min<std::size_t>(loaCount - 1, l.lastLoa));
            f.baseM = float(b.baseM);
            f.heightM = float(b.heightM);
            f.osmId = b.osmId;
            f.name = b.name;
            setSource(f, b, true, s);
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
            place(pieces[j][0].mesh, f.id, 0, f.lastLoa);
            emit(std::move(pieces[j][0].mesh));
            break;
        }
        case Job::Kind::Block: {
            const std::size_t k = job.level;
            const Cell &cell = g.cellLoas[k].cells[job.index];
            pack::Feature f = makeFeature(nextId++, pack::FeatureKind::Block, k + 1, nullptr);
            f.lastLoa = static_cast<std::uint8_t>(k + 1);
            f.boundsM = unionBounds(cell.shape);
            f.heightM = float(cell.mean());
            f.sigmaM = float(cell.sigma());
            f.styleClass = cell.sparse ? 1 : 0;
            f.source = blockSource;
            if (k + 1 < g.cellLoas.size() && cell.parent != 0xFFFFFFFFu)
                f.generalizesTo = blockFeature[k + 1][cell.parent];
            blockFeature[k][job.index] = f.id;
            sc.features.push_back(f);
            place(pieces[j][0].mesh, f.id, k + 1, k + 1);
            emit(std::move(pieces[j][0].mesh));
            sc.loaItemCounts[k + 1]++;
            break;
        }
        case Job::Kind::Building: {
            // LOA0: every (non-landmark) building from its own footprint.
            sc.loaItemCounts[0]++;
            if (g.landmarkOf[job.index] >= 0) break;
            const Building &b = data.buildings[job.index];
            pack::Feature f = makeFeature(nextId++, pack::FeatureKind::Building, 0, &b.footprint);
            f.baseM = float(b.baseM);
            f.heightM = float(b.heightM);
            f.osmId = b.osmId;
            f.name = b.name;
            setSource(f, b, false, s);
            if (g.buildingCell[job.index] && !g.cellLoas.empty())
                f.generalizesTo = blockFeature[0][*g.buildingCell[job.index]];
            sc.features.push_back(f);
            place(pieces[j][0].mesh, f.id, 0, 0);
            emit(std::move(pieces[j][0].mesh));
            break;
        }
        case Job::Kind::Road: {
            const Road &r = data.roads[job.index];
            for (Piece &p : pieces[j]) {
                pack::Feature f = makeFeature(nextId++, pack::FeatureKind::Road, p.first, nullptr);
                f.flags = p.flags;
                f.boundsM = p.boundsM;
                f.styleClass = r.styleClass;
                f.lastLoa = p.last;
                f.osmId = r.osmId;
                f.name = r.name;
                sc.features.push_back(f);
                place(p.mesh, f.id, p.first, p.last);
                if (p.mesh.hasIndices()) sc.items.push_back(std::move(p.mesh));
                pack::Feature casing = f;
                casing.id = nextId++;
                casing.styleClass =
                    static_cast<std::uint8_t>(pack::kRoadOutlineStyle + r.styleClass);
                sc.features.push_back(casing);
                place(p.casing, casing.id, p.first, p.last);
                p.casing.casingOf = f.id;
                emit(std::move(p.casing));
            }
            break;
        }
        case Job::Kind::Area: {
            const Area &a = data.areas[job.index];
            const auto kind = a.cls == AreaClass::Water  ? pack::FeatureKind::Water
                              : a.cls == AreaClass::Wood ? pack::FeatureKind::Wood
                                                         : pack::FeatureKind::Green;
            for (Piece &p : pieces[j]) {
                pack::Feature f = makeFeature(nextId++, kind, p.first, nullptr);
                f.flags = p.flags;
                f.boundsM = p.boundsM;
                f.styleClass = static_cast<std::uint8_t>(a.cls);
                f.lastLoa = p.last;
                f.osmId = a.osmId;
                f.name = a.name;
                f.source = a.source;
                if (!p.mesh.hasIndices()) continue;
                if (p.fuzzy) f.heightM = 12.0f;
                sc.features.push_back(f);
                place(p.mesh, f.id, p.first, p.last);
                emit(std::move(p.mesh));
            }
            break;
        }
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

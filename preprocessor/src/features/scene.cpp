// SPDX-License-Identifier: MIT
// The feature table and each feature's geometry. Two passes: the geometry of every feature
// (extrusions, CGAL caps, road buffers per LOA) is a pure function of one source object, made
// concurrently, each on the rank that owns the object's shard (split/Split.h); ids, cross
// references and counts are then handed out in one ordered pass, so they never depend on who
// made what.
#include "features/scene.h"

#include "features/pieces.h"
#include "generalize/loascale.h"
#include "geom/clip.h"
#include "geom/order.h"
#include "split/SceneWire.h"
#include "split/Split.h"
#include "split/ToWriter.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace loamap::prep {

namespace {

pack::Feature makeFeature(std::uint32_t id, pack::FeatureKind kind, std::size_t loa,
                          const std::array<float, 4> &boundsM) {
    pack::Feature f;
    f.id = id;
    f.kind = kind;
    f.loa = static_cast<std::uint8_t>(loa);
    f.boundsM = boundsM;
    return f;
}

// One source object whose geometry is one job. Every rank lists every job (the ids follow
// their order): 8 bytes each, not 40 with the point its maker was found from. The buildings
// are not jobs: they are meshed where they are held and numbered by rank 0 (buildingIds).
struct Job {
    enum class Kind : std::uint8_t { Landmark, Block, Road, Area } kind;
    std::uint8_t level = 0;  ///< blocks: the cell LOA (LOA k + 1)
    std::int16_t maker = 0;  ///< the rank owning the shard of the job's point (ItemMesh::kMaxRanks)
    std::uint32_t index = 0; ///< into landmarks, roads or areas; the cell for blocks
};
static_assert(sizeof(Job) == 8, "a job is 8 bytes");

// A mesh's vectors trimmed to their size: meshes grow by push_back, and their spare capacity,
// kept until the tiles are encoded, was a tenth of a pack's peak RSS (205 against 184 MiB on
// the 23k extract).
void trim(ItemMesh &mesh) {
    mesh.geo().positions.shrink_to_fit(), mesh.geo().normals.shrink_to_fit(),
        mesh.geo().indices.shrink_to_fit();
    for (PrismPart &p : mesh.geo().prisms) {
        p.polygon.outer.shrink_to_fit(), p.cap.shrink_to_fit();
        for (Ring &h : p.polygon.holes)
            h.shrink_to_fit();
    }
    mesh.geo().prisms.shrink_to_fit();
    leaveOutTriangles(mesh.geo()); // made again where a codec needs them
}

std::vector<Piece> trimmed(std::vector<Piece> pieces) {
    for (Piece &p : pieces) {
        trim(p.mesh);
        if (p.casingIfAny()) trim(p.casing());
    }
    return pieces;
}

std::vector<Piece> one(ItemMesh &&mesh) {
    finishBounds(mesh);
    std::vector<Piece> pieces(1);
    pieces[0].mesh = std::move(mesh);
    return trimmed(std::move(pieces));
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

void releaseBlockShapes(Generalization &g, const SourceData &data, const Split &split, bool all) {
    const ShardGrid shards = shardsOf(data, split);
    for (LoaLevel &loa : g.cellLoas)
        for (Cell &cell : loa.cells) {
            const auto &b = cell.blockBoxM; // the point that owns the block's job (buildScene)
            if (all || (cell.block && shards.ownerOfPoint({0.5 * (b[0] + b[2]),
                                                           0.5 * (b[1] + b[3])}) != split.rank()))
                std::vector<Polygon>().swap(cell.shape);
        }
}

Scene buildScene(const SourceData &data, const Generalization &g, const Settings &s,
                 const Split &split) {
    Scene sc;
    const std::size_t loaCount = g.cellLoas.size() + 1;
    sc.loaCount = loaCount;
    sc.scale = g.scale;
    sc.loaItemCounts.assign(loaCount, 0);

    // The jobs in id order: landmarks, blocks top-down (a child refers to its parent's
    // feature), then (numbered after the blocks, from the buildings' own map below) the
    // buildings, then roads and areas in spatial order.
    std::vector<Job> jobs;
    const ShardGrid shards = shardsOf(data, split);
    const auto makeJob = [&](Job::Kind kind, std::size_t index, std::size_t level, glm::dvec2 at) {
        return Job{
            kind, static_cast<std::uint8_t>(level),
            static_cast<std::int16_t>(shards.ownerOfPoint(at)), // < ItemMesh::kMaxRanks (main)
            static_cast<std::uint32_t>(index)};
    };
    const auto onMap = [](const Road &r) { return r.weight >= 1 && r.drawn; }; // not footways
    {
        // Reserved exactly, as the item and feature tables below: growth by doubling would
        // leave up to half unused at the peak, on every rank.
        std::size_t n = g.landmarks.size() + data.areas.size();
        for (const LoaLevel &loa : g.cellLoas)
            for (const Cell &cell : loa.cells)
                n += cell.block ? 1 : 0;
        for (const Road &r : data.roads)
            n += onMap(r) ? 1 : 0;
        jobs.reserve(n);
    }
    for (std::size_t i = 0; i < g.landmarks.size(); ++i)
        jobs.push_back(makeJob(Job::Kind::Landmark, i, 0, g.landmarks[i].record.centroidM));
    for (std::size_t k = g.cellLoas.size(); k-- > 0;)
        for (std::size_t c = 0; c < g.cellLoas[k].cells.size(); ++c)
            if (const Cell &cell = g.cellLoas[k].cells[c]; cell.block) {
                const auto &b = cell.blockBoxM;
                jobs.push_back(
                    makeJob(Job::Kind::Block, c, k, {0.5 * (b[0] + b[2]), 0.5 * (b[1] + b[3])}));
            }
    // A road's middle, an area's box centre (LineSummary::pointM: where a rank holds part of
    // the lines, its own are those it makes).
    std::vector<glm::dvec2> roadPoints(data.roads.size()), areaPoints(data.areas.size());
    for (std::size_t i = 0; i < roadPoints.size(); ++i)
        roadPoints[i] = roadSummary(data, split, i).pointM;
    for (std::size_t i = 0; i < areaPoints.size(); ++i)
        areaPoints[i] = areaSummary(data, split, i).pointM;
    const auto itself = [](glm::dvec2 p) { return p; };
    for (const std::size_t ri : spatialOrder(roadPoints, data.boundsM, itself)) {
        if (!onMap(data.roads[ri])) continue; // footways, service roads
        jobs.push_back(makeJob(Job::Kind::Road, ri, 0, roadPoints[ri]));
    }
    for (const std::size_t ai : spatialOrder(areaPoints, data.boundsM, itself))
        jobs.push_back(makeJob(Job::Kind::Area, ai, 0, areaPoints[ai]));

    // Cut out of the woods this rank makes (it holds the waters that meet them).
    std::vector<std::pair<std::array<double, 4>, const Polygon *>> waters;
    for (std::size_t i = 0; i < data.areas.size(); ++i)
        if (data.areas[i].cls == AreaClass::Water && areaHeld(split, i))
            waters.emplace_back(bounds(data.areas[i].polygon), &data.areas[i].polygon);

    // The pieces go to rank 0 (it writes the features and plans the tiles); to every other
    // rank only how many features each job makes, by which they all number them alike.
    const auto featuresOf = [&](std::size_t j, const std::vector<Piece> &made) {
        std::uint32_t n = 0;
        for (const Piece &p : made)
            n += jobs[j].kind == Job::Kind::Road   ? 2
                 : jobs[j].kind != Job::Kind::Area ? 1
                 : p.mesh.hasIndices()             ? 1
                                                   : 0;
        return n;
    };
    auto made = mapOwnedToWriter<std::vector<Piece>, std::uint32_t>(
        split, jobs.size(), [&](std::size_t j) { return jobs[j].maker; }, resolveThreads(s.threads),
        [&](std::size_t j) -> std::vector<Piece> {
            const Job &job = jobs[j];
            ItemMesh mesh;
            switch (job.kind) {
            case Job::Kind::Landmark:
                return one(buildingMesh(buildingAt(data, split, g.landmarks[job.index].building),
                                        true, s));
            case Job::Kind::Block: {
                // Each block's outline simplified to its LOA's tolerance.
                const Cell &cell = g.cellLoas[job.level].cells[job.index];
                if (cell.elsewhere) return one(std::move(mesh)); // a feature without geometry
                std::vector<Polygon> shape =
                    clip::simplify(cell.shape, toleranceOf(g.scale, job.level + 1, s));
                if (shape.empty()) shape = cell.shape;
                for (const Polygon &p : shape)
                    extrude(mesh, p, 0.0f, float(cell.mean()));
                return one(std::move(mesh));
            }
            case Job::Kind::Road:
                return trimmed(roadPieces(data.roads[job.index], g, data, s, loaCount));
            case Job::Kind::Area:
                return trimmed(areaPieces(data.areas[job.index], g, data, s, loaCount, waters));
            }
            return {};
        },
        featuresOf);
    std::vector<std::vector<Piece>> &pieces = made.first; // (lambdas capture no bindings)
    const std::vector<std::uint32_t> &featureCounts = made.second;
    // The buildings' pieces, made where they are held: by slot (rank 0: every building's).
    auto buildingPieces = mapHeldBuildings<std::vector<Piece>>(
        data, split, resolveThreads(s.threads), [&](std::size_t slot) -> std::vector<Piece> {
            if (g.landmarkOf(indexOf(split, slot)) >= 0) return {}; // drawn as its landmark
            if (data.buildings[slot].context) return {};            // the neighbour's
            return one(buildingMesh(data.buildings[slot], false, s));
        });
    for (std::size_t i = 0; i < buildingPieces.size() && split.size() > 1; ++i)
        if (data.buildings[i].away)            // rank 0: another rank's
            for (Piece &p : buildingPieces[i]) // < ItemMesh::kMaxRanks (main)
                p.mesh.remote.rank = std::int16_t(shards.ownerOfPoint(data.buildings[i].centroidM));

    for (std::size_t j = 0; j < jobs.size(); ++j)
        if (const int maker = jobs[j].maker; maker != split.rank())
            for (Piece &p : pieces[j]) {
                p.mesh.remote.rank = std::int16_t(maker); // < ItemMesh::kMaxRanks (main)
                if (p.casingIfAny()) p.casing().remote.rank = std::int16_t(maker);
            }

    // Ids, references and counts, in job order. Blocks come from the buildings' source (when
    // they all share one).
    std::uint8_t blockSource = pack::kFeatureSourceOsm;
    if (const auto &held = holdingOf(split).buildings) {
        if (held->commonSource >= 0) blockSource = std::uint8_t(held->commonSource);
    } else if (!data.buildings.empty() &&
               std::all_of(data.buildings.begin(), data.buildings.end(),
                           [&](const Building &b) { return b.source == data.buildings[0].source; }))
        blockSource = data.buildings[0].source;
    // The feature and item tables are the pack's: rank 0 writes the one and plans the tiles
    // from the other, so it keeps all of both (another rank's items as summaries); another rank
    // keeps the features and items of the jobs it made (draping reads their footprints' boxes),
    // the only pieces it holds, and every rank numbers them alike. Both are reserved exactly,
    // since growth by doubling would leave up to half unused at the peak.
    std::vector<std::uint8_t> keeps(jobs.size(), 1);
    if (split.rank() != 0)
        for (std::size_t j = 0; j < jobs.size(); ++j)
            keeps[j] = jobs[j].maker == split.rank();
    std::size_t itemCount = 0, featureCount = 0;
    const auto drawsSomething = [](const ItemMesh *m) {
        return m && (m->hasIndices() || m->hasPrisms());
    };
    for (std::size_t j = 0; j < jobs.size(); ++j) {
        const std::size_t before = featureCount;
        if (jobs[j].kind == Job::Kind::Block || jobs[j].kind == Job::Kind::Landmark) ++featureCount;
        const std::size_t itemsBefore = itemCount;
        for (const Piece &p : pieces[j]) {
            itemCount += drawsSomething(&p.mesh) + drawsSomething(p.casingIfAny());
            if (jobs[j].kind == Job::Kind::Road) featureCount += 2;
            if (jobs[j].kind == Job::Kind::Area && p.mesh.hasIndices()) ++featureCount;
        }
        if (!keeps[j]) featureCount = before, itemCount = itemsBefore;
    }
    for (const std::vector<Piece> &made1 : buildingPieces)
        for (const Piece &p : made1)
            itemCount += drawsSomething(&p.mesh), ++featureCount;
    sc.items.reserve(itemCount);
    sc.features.reserve(featureCount + 2); // + the terrain's two (pipeline/pipeline.cpp)
    std::uint32_t nextId = 1;
    std::size_t j = 0; // the job being numbered
    auto addFeature = [&](const pack::Feature &f) {
        if (keeps[j]) sc.features.push_back(f);
    };
    auto emit = [&](ItemMesh &&m) {
        if (keeps[j] && (m.hasIndices() || m.hasPrisms())) sc.items.push_back(std::move(m));
    };
    // A landmark's, block's or building's one item, where this rank holds the job's pieces.
    auto emitFirst = [&](std::uint32_t id, std::size_t first, std::size_t last) {
        if (!keeps[j]) return;
        place(pieces[j][0].mesh, id, first, last);
        emit(std::move(pieces[j][0].mesh));
    };
    std::vector<std::vector<std::uint32_t>> blockFeature(g.cellLoas.size());
    for (std::size_t k = 0; k < g.cellLoas.size(); ++k)
        blockFeature[k].assign(g.cellLoas[k].cells.size(), 0);
    // LOA0: every (non-landmark) building from its own footprint, after the blocks.
    const auto numberBuildings = [&]() {
        const std::size_t own = buildingCount(data, split) - data.contextBuildings;
        sc.loaItemCounts[0] += own;
        const std::vector<std::uint32_t> ids = buildingIds(data, g, nextId, split);
        nextId += static_cast<std::uint32_t>(own - g.landmarks.size());
        std::vector<std::size_t> slots; // in id order
        for (std::size_t slot = 0; slot < ids.size(); ++slot)
            if (ids[slot] != 0) slots.push_back(slot);
        std::sort(slots.begin(), slots.end(),
                  [&](std::size_t a, std::size_t b) { return ids[a] < ids[b]; });
        for (const std::size_t slot : slots) {
            const Building &b = data.buildings[slot];
            pack::Feature f =
                makeFeature(ids[slot], pack::FeatureKind::Building, 0, footprintBox(b));
            f.baseM = float(b.baseM);
            f.heightM = float(b.heightM);
            f.osmId = b.osmId;
            f.name = b.name();
            setSource(f, b, false, s);
            if (g.buildingCell[slot] && !g.cellLoas.empty())
                f.generalizesTo = blockFeature[0][*g.buildingCell[slot]];
            sc.features.push_back(f);
            if (buildingPieces[slot].empty()) continue;
            ItemMesh &m = buildingPieces[slot][0].mesh;
            place(m, f.id, 0, 0);
            if (m.hasIndices() || m.hasPrisms()) sc.items.push_back(std::move(m));
            std::vector<Piece>().swap(buildingPieces[slot]);
        }
    };
    bool buildingsNumbered = false;
    for (; j < jobs.size(); ++j) {
        const Job &job = jobs[j];
        if (!buildingsNumbered && job.kind != Job::Kind::Landmark && job.kind != Job::Kind::Block)
            numberBuildings(), buildingsNumbered = true;
        switch (job.kind) {
        case Job::Kind::Landmark: {
            // One feature each, stored once for LOA0 and every LOA until its d_end.
            const LandmarkInfo &l = g.landmarks[job.index];
            const Building &b = l.record;
            pack::Feature f =
                makeFeature(nextId++, pack::FeatureKind::Landmark, 0, footprintBox(b));
            f.flags = pack::kFeatureFlagLandmark;
            f.landmarkIndex = static_cast<std::uint32_t>(job.index);
            f.lastLoa = static_cast<std::uint8_t>(std::min<std::size_t>(loaCount - 1, l.lastLoa));
            f.baseM = float(b.baseM);
            f.heightM = float(b.heightM);
            f.osmId = b.osmId;
            f.name = l.name;
            setSource(f, b, true, s);
            addFeature(f);
            pack::Landmark lm;
            lm.featureId = f.id;
            lm.level = l.level;
            lm.osmId = b.osmId;
            lm.name = l.name;
            lm.centroidM = {float(b.centroidM.x), float(b.centroidM.y)};
            lm.radiusM = float(l.radiusM);
            lm.heightM = float(b.heightM);
            lm.weight = float(l.weight);
            lm.dStartM = float(l.dStartM);
            lm.dEndM = float(l.dEndM);
            sc.landmarks.push_back(lm);
            emitFirst(f.id, 0, f.lastLoa);
            break;
        }
        case Job::Kind::Block: {
            const std::size_t k = job.level;
            const Cell &cell = g.cellLoas[k].cells[job.index];
            pack::Feature f =
                makeFeature(nextId++, pack::FeatureKind::Block, k + 1, cell.blockBoxM);
            f.lastLoa = static_cast<std::uint8_t>(k + 1);
            f.heightM = float(cell.mean());
            f.sigmaM = float(cell.sigma());
            f.styleClass = cell.sparse ? 1 : 0;
            f.source = blockSource;
            if (k + 1 < g.cellLoas.size() && cell.parent != 0xFFFFFFFFu)
                f.generalizesTo = blockFeature[k + 1][cell.parent];
            blockFeature[k][job.index] = f.id;
            addFeature(f);
            if (!cell.elsewhere) { // else the neighbouring pack draws it
                emitFirst(f.id, k + 1, k + 1);
                sc.loaItemCounts[k + 1]++;
            }
            break;
        }
        case Job::Kind::Road: {
            if (!keeps[j]) { // another rank's: numbered from its count
                nextId += featureCounts[j];
                break;
            }
            const Road &r = data.roads[job.index];
            for (Piece &p : pieces[j]) {
                pack::Feature f =
                    makeFeature(nextId++, pack::FeatureKind::Road, p.first, p.boundsM);
                f.flags = p.flags;
                f.styleClass = r.styleClass;
                f.lastLoa = p.last;
                f.osmId = r.osmId;
                f.name = r.name;
                addFeature(f);
                place(p.mesh, f.id, p.first, p.last);
                if (p.mesh.hasIndices() && keeps[j]) sc.items.push_back(std::move(p.mesh));
                pack::Feature casing = f;
                casing.id = nextId++;
                casing.styleClass =
                    static_cast<std::uint8_t>(pack::kRoadOutlineStyle + r.styleClass);
                addFeature(casing);
                place(p.casing(), casing.id, p.first, p.last);
                p.casing().casingOf = f.id;
                emit(std::move(p.casing()));
            }
            break;
        }
        case Job::Kind::Area: {
            if (!keeps[j]) {
                nextId += featureCounts[j];
                break;
            }
            const Area &a = data.areas[job.index];
            const auto kind = a.cls == AreaClass::Water  ? pack::FeatureKind::Water
                              : a.cls == AreaClass::Wood ? pack::FeatureKind::Wood
                              : a.cls == AreaClass::Road ? pack::FeatureKind::Road
                                                         : pack::FeatureKind::Green;
            for (Piece &p : pieces[j]) {
                pack::Feature f = makeFeature(nextId++, kind, p.first, p.boundsM);
                f.flags = p.flags;
                f.styleClass =
                    a.cls == AreaClass::Road ? a.roadStyle : static_cast<std::uint8_t>(a.cls);
                f.lastLoa = p.last;
                f.osmId = a.osmId;
                f.name = a.name;
                f.source = a.source;
                if (!p.mesh.hasIndices()) continue;
                if (p.fuzzy) f.heightM = 12.0f;
                addFeature(f);
                place(p.mesh, f.id, p.first, p.last);
                emit(std::move(p.mesh));
            }
            break;
        }
        }
        std::vector<Piece>().swap(pieces[j]); // its meshes moved to the items: free the shells
    }
    if (!buildingsNumbered) numberBuildings();
    sc.nextFeatureId = nextId; // ids rise in job order

    std::sort(sc.features.begin(), sc.features.end(),
              [](const auto &x, const auto &y) { return x.id < y.id; });
    // Faces CGAL could not triangulate (each item is stored once).
    for (const ItemMesh &m : sc.items)
        if (m.failedPolygons > 0) {
            sc.failedPolygons += m.failedPolygons;
            if (sc.warnings.size() < 5) sc.warnings.push_back(m.geo().failure);
        }
    return sc;
}

} // namespace loamap::prep

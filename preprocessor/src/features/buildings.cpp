// SPDX-License-Identifier: MIT
// LOA0's buildings as features (features/scene.cpp): where each one's geometry and source come
// from, and their ids, which follow one spatial order over every building.
#include "features/pieces.h"
#include "generalize/loascale.h"
#include "geom/order.h"
#include "split/Split.h"

#include <stdexcept>

namespace loamap::prep {

bool keepsModelMesh(const Building &b, bool landmark, const Settings &s) {
    using G = Settings::ModelGeometry;
    return hasModelMesh(b) &&
           (s.modelGeometry == G::All || (landmark && s.modelGeometry == G::Landmarks));
}

void setSource(pack::Feature &f, const Building &b, bool landmark, const Settings &s) {
    f.source = b.source;
    f.lodTenths = b.lodTenths;
    f.modelMesh = keepsModelMesh(b, landmark, s);
}

ItemMesh buildingMesh(const Building &b, bool landmark, const Settings &s) {
    ItemMesh mesh;
    if (keepsModelMesh(b, landmark, s)) {
        mesh.geo().positions = b.mesh()->positions;
        mesh.geo().normals = b.mesh()->normals;
        mesh.geo().indices = b.mesh()->indices;
        for (glm::vec3 &p : mesh.geo().positions)
            p.z += float(b.baseM);
    } else {
        extrude(mesh, b.footprint(), float(b.baseM), float(b.heightM), b.baseM > 0.0);
    }
    return mesh;
}

std::vector<std::uint32_t> buildingIds(const SourceData &data, const Generalization &g,
                                       std::uint32_t first, const Split &split) {
    std::vector<std::uint32_t> ids(data.buildings.size(), 0);
    std::vector<std::vector<std::uint8_t>> perRank(std::size_t(split.size()));
    if (split.rank() == 0) {
        std::uint32_t next = first;
        for (const std::size_t i : spatialOrder(data.buildings, data.boundsM,
                                                [](const Building &b) { return b.centroidM; }))
            if (g.landmarkOf(i) < 0 && !data.buildings[i].context) ids[i] = next++;
        if (split.size() <= 1) return ids;
        const ShardGrid shards = shardsOf(data, split);
        std::vector<std::vector<std::uint32_t>> of(perRank.size());
        for (std::size_t i = 0; i < data.buildings.size(); ++i)
            if (data.buildings[i].away) // in index order: the order of the owner's slots
                of[std::size_t(shards.ownerOfPoint(data.buildings[i].centroidM))].push_back(ids[i]);
        for (std::size_t r = 1; r < perRank.size(); ++r) {
            wire::Writer w;
            w.pods(of[r]);
            perRank[r] = std::move(w.bytes());
        }
    }
    const auto got = split.allToAll(std::move(perRank));
    if (split.rank() == 0) return ids;
    wire::Reader rd(got[0]);
    bool ok = rd.pods(ids) && rd.done() && ids.size() == data.buildings.size();
    const std::uint64_t end = std::uint64_t(first) + buildingCount(data, split) -
                              g.landmarks.size() - data.contextBuildings;
    for (std::size_t slot = 0; ok && slot < ids.size(); ++slot)
        ok = (ids[slot] == 0) ==
                 (g.landmarkOf(indexOf(split, slot)) >= 0 || data.buildings[slot].context) &&
             (ids[slot] == 0 || (ids[slot] >= first && ids[slot] < end));
    if (!ok) throw std::runtime_error("rank 0 sent building ids that do not decode");
    return ids;
}

} // namespace loamap::prep

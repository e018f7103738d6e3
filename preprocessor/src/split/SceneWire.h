// SPDX-License-Identifier: MIT
// ItemMesh on the wire (split/Wire.h): whole, for the rank that encodes its tile, or as the
// summary every other rank keeps (ItemMesh::Remote).
#pragma once

#include "features/scene.h"
#include "split/Wire.h"

namespace loamap::prep::wire {

inline void write(Writer &w, const ItemMesh &m) {
    w.pod(m.featureId), w.pod(m.firstLoa), w.pod(m.lastLoa), w.pod(m.casingOf);
    w.pod(std::uint64_t(m.geo().prisms.size()));
    for (const PrismPart &p : m.geo().prisms) {
        write(w, p.polygon);
        w.pod(p.baseM), w.pod(p.topM), w.pod(p.flags), w.pod(std::uint8_t(p.outlined));
        w.pods(p.cap);
        w.pods(p.line.points), w.pod(std::uint8_t(p.line.cutStart | p.line.cutEnd << 1));
        w.pod(p.halfWidthM), w.pod(p.toleranceM);
    }
    w.pods(m.geo().positions), w.pods(m.geo().normals), w.pods(m.geo().indices);
    w.pod(std::uint8_t(m.geo().trianglesLeftOut)), w.pod(m.geo().leftOutTriangles);
    w.pod(m.boundsM), w.pod(m.failedPolygons);
    w.str(m.geo().failure);
}
inline bool read(Reader &r, ItemMesh &m) {
    std::uint64_t parts = 0;
    if (!r.pod(m.featureId) || !r.pod(m.firstLoa) || !r.pod(m.lastLoa) || !r.pod(m.casingOf) ||
        !r.pod(parts) || parts > (1u << 30))
        return false;
    m.geo().prisms.resize(parts);
    for (PrismPart &p : m.geo().prisms) {
        std::uint8_t outlined = 0, cuts = 0;
        if (!read(r, p.polygon) || !r.pod(p.baseM) || !r.pod(p.topM) || !r.pod(p.flags) ||
            !r.pod(outlined) || !r.pods(p.cap) || !r.pods(p.line.points) || !r.pod(cuts) ||
            !r.pod(p.halfWidthM) || !r.pod(p.toleranceM))
            return false;
        p.outlined = outlined != 0;
        p.line.cutStart = cuts & 1, p.line.cutEnd = (cuts & 2) != 0;
    }
    std::uint8_t leftOut = 0;
    const bool ok = r.pods(m.geo().positions) && r.pods(m.geo().normals) &&
                    r.pods(m.geo().indices) && r.pod(leftOut) && r.pod(m.geo().leftOutTriangles) &&
                    r.pod(m.boundsM) && r.pod(m.failedPolygons) && r.str(m.geo().failure);
    m.geo().trianglesLeftOut = leftOut != 0;
    return ok;
}

/** What a remote copy keeps: bounds, failure counts and the geometry's summary. */
inline void writeSummary(Writer &w, const ItemMesh &m) {
    w.pod(std::uint32_t(m.triangleCount()));
    w.pod(std::uint8_t(m.hasPrisms() ? 1 : 0)); // and whether it has indices: triangles > 0
    w.pod(m.boundsM), w.pod(m.failedPolygons);
    w.str(m.geo().failure);
}
/** Reads a summary into `m` as a remote copy made by `rank`. */
inline bool readSummary(Reader &r, ItemMesh &m, int rank) {
    std::uint8_t has = 0;
    std::string failure;
    const bool ok = r.pod(m.remote.triangles) && r.pod(has) && r.pod(m.boundsM) &&
                    r.pod(m.failedPolygons) && r.str(failure);
    m.remote.rank = std::int16_t(rank); // < ItemMesh::kMaxRanks: checked by the split
    m.remote.hasPrisms = (has & 1) != 0;
    m.release(); // a remote copy holds no geometry, but the failure message when there is one
    if (!failure.empty()) m.geo().failure = std::move(failure);
    return ok;
}

} // namespace loamap::prep::wire

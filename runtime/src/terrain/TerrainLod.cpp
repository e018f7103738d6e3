// SPDX-License-Identifier: MIT
#include "TerrainLod.h"

#include <loamap/pack/Format.h>

#include <algorithm>
#include <cmath>

namespace loamap {

TerrainLod::TerrainLod(const pack::Manifest &m) : mManifest(m) {
    for (std::uint32_t i = 0; i < m.tiles.size(); ++i) {
        const pack::TileEntry &t = m.tiles[i];
        if (t.loa != pack::kTerrainLoa) continue;
        mTile[{t.level, t.x, t.y}] = i;
        mMaxLevel = std::max(mMaxLevel, t.level);
        if (t.level == 0) mRoots.push_back(i);
    }
}

TerrainLod::Selection TerrainLod::select(const View &v, const Request &request,
                                         const Failed &failed) const {
    Selection out;
    for (std::uint32_t r : mRoots)
        visit(r, v, request, failed, out);
    return out;
}

void TerrainLod::visit(std::uint32_t idx, const View &v, const Request &request,
                       const Failed &failed, Selection &out) const {
    const pack::TileEntry &t = mManifest.tiles[idx];
    if (!bentBoxInFrustum(*v.frustum, t.boundsM, *v.bend)) return;
    const glm::dvec3 e = v.eyeEnu;
    const glm::dvec3 q(std::clamp(e.x, double(t.boundsM[0]), double(t.boundsM[3])),
                       std::clamp(e.y, double(t.boundsM[1]), double(t.boundsM[4])),
                       std::clamp(e.z, double(t.boundsM[2]), double(t.boundsM[5])));
    const double dist = std::max(1.0, glm::distance(e, q));
    const double cell = double(t.boundsM[3] - t.boundsM[0]) / double(pack::kTerrainTileCells);
    const double px = cell * v.heightPx / (2.0 * dist * std::tan(glm::radians(v.fovYDeg) * 0.5));
    if (px > v.pixelError && t.level < mMaxLevel) {
        std::vector<std::uint32_t> kids;
        for (std::uint32_t k = 0; k < 4; ++k) {
            auto it = mTile.find({t.level + 1, t.x * 2 + (k & 1), t.y * 2 + (k >> 1)});
            if (it != mTile.end()) kids.push_back(it->second);
        }
        bool ready = !kids.empty();
        for (std::uint32_t c : kids)
            ready = request(c) && ready;
        if (ready) {
            for (std::uint32_t c : kids)
                visit(c, v, request, failed, out);
            return;
        }
    }
    ++out.needed;
    if (failed(idx)) return;
    if (request(idx)) out.tiles.push_back(idx);
}

} // namespace loamap

// SPDX-License-Identifier: MIT
#include "RoadLinesPass.h"

#include "gl/Draw.h"
#include "gl/Interface.h"
#include "route/RoutePass.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace loamap {

namespace {

// A road's width with its casing (m) by style class, as loamap-pack makes it by default
// (twice Settings::halfWidthM, plus pack::kPrismOutlineWidthM each side): the ribbon fades out
// where that is twice the minimum on screen. A pack made with other --half-widths only moves
// where the ribbon fades; it stays under the road's surface.
constexpr float kRoadWidthM[9] = {6.0f, 10.0f, 12.0f, 14.0f, 18.0f, 26.0f, 10.0f, 12.0f, 4.0f};

} // namespace

void RoadLinesPass::set(const pack::RoadNetwork &network) {
    // Minor classes first: where ribbons cross, the major road's is drawn over the minor's.
    std::vector<std::size_t> order(network.roads.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return network.roads[a].roadClass < network.roads[b].roadClass;
    });
    RouteRibbon all;
    std::vector<glm::dvec3> points;
    for (const std::size_t i : order) {
        const pack::NetworkRoad &road = network.roads[i];
        if (road.firstLoa == pack::kRoadNotDrawn || road.firstLoa > road.lastLoa) continue;
        points.clear();
        for (const std::uint32_t n : road.nodes)
            points.emplace_back(network.nodesM[n][0], network.nodesM[n][1],
                                network.nodeHeightsM.empty() ? 0.0 : network.nodeHeightsM[n]);
        RouteRibbon r = routeRibbon(points);
        // The road's style class is its highway weight (0..5); both LOAs fit in 4 bits
        // (LOAMAP_MAX_LOAS is 16): one exact float carries them to the vertex stage.
        const float code = float(std::min<int>(road.roadClass, 15) + 16 * road.firstLoa +
                                 256 * std::min<int>(road.lastLoa, LOAMAP_MAX_LOAS - 1));
        const auto base = std::uint32_t(all.vertices.size());
        for (RouteRibbon::Vertex &v : r.vertices) {
            v.along = code;
            all.vertices.push_back(v);
        }
        for (const std::uint32_t x : r.indices)
            all.indices.push_back(base + x);
    }
    uploadRibbon(mMesh, all);
}

std::uint64_t RoadLinesPass::draw(const gl::Program &program, const Camera &camera, int height,
                                  const MapStyle &style) const {
    if (mMesh.indexCount == 0 || !(style.roadMinWidthPx > 0.0f)) return 0;
    program.use();
    program.set("u_widthPx", style.roadMinWidthPx);
    program.set("u_metresPerPxAt1M", metresPerPxAt1M(camera, height));
    // Below the road surfaces near the camera (their tops stand 0.35 m and more above the
    // ground, areas at most 0.1 m), above the areas far away: the lift grows by 1 m per 10 km,
    // a 24-bit depth buffer's step there with the near plane at distance / 1000.
    program.set("u_liftM", 0.3f);
    program.set("u_liftPerM", 1e-4f);
    program.setFloatArray("u_roadWidthM", kRoadWidthM, int(std::size(kRoadWidthM)));
    program.setVec4Array("u_roadColor", &style.roadColours[0].x, int(style.roadColours.size()));
    gl::setPassState(gl::PassState::OverlayInFront);
    gl::drawTriangles(mMesh.vao, mMesh.indexCount);
    gl::setPassState(gl::PassState::Opaque);
    return std::uint64_t(mMesh.indexCount / 3);
}

} // namespace loamap

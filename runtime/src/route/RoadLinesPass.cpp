// SPDX-License-Identifier: MIT
#include "RoadLinesPass.h"

#include "gl/Draw.h"
#include "gl/Interface.h"
#include "route/RoutePass.h"
#include "view/Culling.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace loamap {

namespace {

// A road's width with its casing (m) by style class, as loamap-pack makes it by default
// (twice Settings::halfWidthM, plus pack::kPrismOutlineWidthM each side): the ribbon fades out
// where that is twice the minimum on screen. A pack made with other --half-widths only moves
// where the ribbon fades; it stays under the road's surface.
constexpr float kRoadWidthM[9] = {6.0f, 10.0f, 12.0f, 14.0f, 18.0f, 26.0f, 10.0f, 12.0f, 4.0f};

} // namespace

void RoadLinesPass::set(const pack::RoadNetwork &network) {
    // Runs of one class (minor classes first: where ribbons cross, the major road's is drawn
    // over the minor's) and one square of a grid 16 squares across the network's extent (at
    // least 200 m): a road belongs to the square of its first node.
    glm::dvec2 lo(1e300), hi(-1e300);
    for (const auto &n : network.nodesM)
        lo = glm::min(lo, glm::dvec2(n[0], n[1])), hi = glm::max(hi, glm::dvec2(n[0], n[1]));
    const double cell = std::max(200.0, std::max(hi.x - lo.x, hi.y - lo.y) / 16.0);
    struct Key {
        int roadClass;
        long cx, cy;
        std::size_t road;
    };
    std::vector<Key> keys;
    for (std::size_t i = 0; i < network.roads.size(); ++i) {
        const pack::NetworkRoad &road = network.roads[i];
        if (road.firstLoa == pack::kRoadNotDrawn || road.firstLoa > road.lastLoa ||
            road.nodes.empty() || road.nodes[0] >= network.nodesM.size())
            continue;
        const auto &n = network.nodesM[road.nodes[0]];
        keys.push_back({road.roadClass, long(std::floor((n[0] - lo.x) / cell)),
                        long(std::floor((n[1] - lo.y) / cell)), i});
    }
    std::stable_sort(keys.begin(), keys.end(), [](const Key &a, const Key &b) {
        return std::tie(a.roadClass, a.cx, a.cy) < std::tie(b.roadClass, b.cx, b.cy);
    });
    RouteRibbon all;
    std::vector<glm::dvec3> points;
    mRuns.clear();
    for (std::size_t k = 0; k < keys.size(); ++k) {
        const Key &key = keys[k];
        const pack::NetworkRoad &road = network.roads[key.road];
        if (k == 0 || key.roadClass != keys[k - 1].roadClass || key.cx != keys[k - 1].cx ||
            key.cy != keys[k - 1].cy)
            mRuns.push_back({std::uint32_t(all.indices.size()),
                             0,
                             key.roadClass,
                             {1e30f, 1e30f, 1e30f, -1e30f, -1e30f, -1e30f}});
        Run &run = mRuns.back();
        points.clear();
        for (const std::uint32_t n : road.nodes) {
            if (n >= network.nodesM.size()) continue;
            const glm::dvec3 p(network.nodesM[n][0], network.nodesM[n][1],
                               n < network.nodeHeightsM.size() ? network.nodeHeightsM[n] : 0.0);
            points.push_back(p);
            for (int c = 0; c < 3; ++c) {
                run.box[std::size_t(c)] = std::min(run.box[std::size_t(c)], float(p[c]));
                run.box[std::size_t(c) + 3] = std::max(run.box[std::size_t(c) + 3], float(p[c]));
            }
        }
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
        run.count = std::uint32_t(all.indices.size()) - run.first;
    }
    uploadRibbon(mMesh, all);
}

std::uint64_t RoadLinesPass::draw(const gl::Program &program, const Camera &camera,
                                  const Bend &bend, int width, int height,
                                  const MapStyle &style) const {
    if (mMesh.indexCount == 0 || !(style.roadMinWidthPx > 0.0f)) return 0;
    const float perPx = metresPerPxAt1M(camera, height);
    // The runs a frame needs: in view, and reaching beyond where their class's surface is
    // twice the minimum wide (the shader's fade: nearer, every vertex of the run is culled).
    const Frustum frustum = frustumPlanes(camera.viewProjection(double(width) / height));
    struct Span {
        std::uint32_t first, count;
    };
    std::vector<Span> spans;
    std::uint64_t triangles = 0;
    for (const Run &r : mRuns) {
        const float fadedWithinM =
            kRoadWidthM[std::clamp(r.roadClass, 0, int(std::size(kRoadWidthM)) - 1)] /
            (perPx * 2.0f * style.roadMinWidthPx);
        double farthest = 0.0;
        for (int c = 0; c < 8; ++c) {
            const glm::dvec3 corner(r.box[c & 1 ? 3 : 0], r.box[c & 2 ? 4 : 1],
                                    r.box[c & 4 ? 5 : 2]);
            farthest = std::max(farthest, glm::distance(corner, camera.eyeEnu));
        }
        if (farthest < fadedWithinM || !bentBoxInFrustum(frustum, r.box, bend)) continue;
        if (!spans.empty() && spans.back().first + spans.back().count == r.first)
            spans.back().count += r.count;
        else
            spans.push_back({r.first, r.count});
        triangles += r.count / 3;
    }
    if (spans.empty()) return 0;
    program.use();
    program.set("u_widthPx", style.roadMinWidthPx);
    program.set("u_metresPerPxAt1M", perPx); // Below the road surfaces near the camera (their tops
                                             // stand 0.35 m and more above the
    // ground, areas at most 0.1 m), above the areas far away: the lift grows by 1 m per 10 km,
    // a 24-bit depth buffer's step there with the near plane at distance / 1000.
    program.set("u_liftM", 0.3f);
    program.set("u_liftPerM", 1e-4f);
    program.setFloatArray("u_roadWidthM", kRoadWidthM, int(std::size(kRoadWidthM)));
    program.setVec4Array("u_roadColor", &style.roadColours[0].x, int(style.roadColours.size()));
    gl::setPassState(gl::PassState::OverlayInFront);
    gl::drawTriangleRanges(mMesh.vao, spans);
    gl::setPassState(gl::PassState::Opaque);
    return triangles;
}

} // namespace loamap

// SPDX-License-Identifier: MIT
#include "RoadLinesPass.h"

#include "codec/RingSimplify.h"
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
    mWays.clear();
    for (const Key &k : keys) {
        const pack::NetworkRoad &road = network.roads[k.road];
        mWays.push_back({road.osmId, road.firstLoa, road.lastLoa});
    }
    std::sort(mWays.begin(), mWays.end());
    std::stable_sort(keys.begin(), keys.end(), [](const Key &a, const Key &b) {
        return std::tie(a.roadClass, a.cx, a.cy) < std::tie(b.roadClass, b.cx, b.cy);
    });
    // Each road's points, and the runs in their order (a run: a range of `keys`).
    std::vector<std::vector<glm::dvec3>> lines(keys.size());
    mRuns.clear();
    std::vector<std::size_t> runStart;
    for (std::size_t k = 0; k < keys.size(); ++k) {
        const Key &key = keys[k];
        if (k == 0 || key.roadClass != keys[k - 1].roadClass || key.cx != keys[k - 1].cx ||
            key.cy != keys[k - 1].cy) {
            mRuns.push_back({{}, key.roadClass, {1e30f, 1e30f, 1e30f, -1e30f, -1e30f, -1e30f}});
            runStart.push_back(k);
        }
        Run &run = mRuns.back();
        for (const std::uint32_t n : network.roads[key.road].nodes) {
            if (n >= network.nodesM.size()) continue;
            const glm::dvec3 p(network.nodesM[n][0], network.nodesM[n][1],
                               n < network.nodeHeightsM.size() ? network.nodeHeightsM[n] : 0.0);
            lines[k].push_back(p);
            for (int c = 0; c < 3; ++c) {
                run.box[std::size_t(c)] = std::min(run.box[std::size_t(c)], float(p[c]));
                run.box[std::size_t(c) + 3] = std::max(run.box[std::size_t(c) + 3], float(p[c]));
            }
        }
    }
    runStart.push_back(keys.size());
    // The versions one after the other, each its runs in order.
    RouteRibbon all;
    mToleranceM.clear();
    std::size_t last = 0; // the indices of the last version kept
    for (const float tolerance : {0.0f, 1.0f, 2.0f, 4.0f, 8.0f, 16.0f, 32.0f}) {
        RouteRibbon version;
        std::vector<Span> spans(mRuns.size());
        for (std::size_t r = 0; r < mRuns.size(); ++r) {
            spans[r].first = std::uint32_t(all.indices.size() + version.indices.size());
            for (std::size_t k = runStart[r]; k < runStart[r + 1]; ++k) {
                const pack::NetworkRoad &road = network.roads[keys[k].road];
                RouteRibbon one =
                    routeRibbon(tolerance > 0.0f ? simplifyLine(lines[k], tolerance) : lines[k]);
                // The road's style class is its highway weight (0..5); both LOAs fit in 4 bits
                // (LOAMAP_MAX_LOAS is 16): one exact float carries them to the vertex stage.
                const float code = float(std::min<int>(road.roadClass, 15) + 16 * road.firstLoa +
                                         256 * std::min<int>(road.lastLoa, LOAMAP_MAX_LOAS - 1));
                const auto base = std::uint32_t(all.vertices.size() + version.vertices.size());
                for (RouteRibbon::Vertex &v : one.vertices) {
                    v.along = code;
                    version.vertices.push_back(v);
                }
                for (const std::uint32_t x : one.indices)
                    version.indices.push_back(base + x);
            }
            spans[r].count =
                std::uint32_t(all.indices.size() + version.indices.size()) - spans[r].first;
        }
        if (tolerance > 0.0f && double(version.indices.size()) > 0.8 * double(last)) continue;
        last = version.indices.size();
        mToleranceM.push_back(tolerance);
        for (std::size_t r = 0; r < mRuns.size(); ++r)
            mRuns[r].versions.push_back(spans[r]);
        all.vertices.insert(all.vertices.end(), version.vertices.begin(), version.vertices.end());
        all.indices.insert(all.indices.end(), version.indices.begin(), version.indices.end());
    }
    uploadRibbon(mMesh, all);
}

std::vector<float> RoadLinesPass::coveredWidths(const pack::Manifest &m,
                                                std::uint32_t idCount) const {
    std::vector<float> out(idCount, 0.0f);
    if (mWays.empty()) return out;
    for (const pack::Feature &f : m.features) {
        if (f.kind != pack::FeatureKind::Road || f.id >= idCount || f.osmId == 0) continue;
        const int cls = f.styleClass >= pack::kRoadOutlineStyle
                            ? f.styleClass - pack::kRoadOutlineStyle
                            : f.styleClass;
        if (cls > 5) continue; // railways, waterways, the coastline: no line of the network
        const auto [lo, hi] = std::equal_range(mWays.begin(), mWays.end(), Way{f.osmId, 0, 0});
        for (auto w = lo; w != hi; ++w)
            if (w->firstLoa <= f.loa && f.lastLoa <= w->lastLoa) out[f.id] = kRoadWidthM[cls];
    }
    return out;
}

std::uint64_t RoadLinesPass::draw(const gl::Program &program, const Camera &camera,
                                  const Bend &bend, int width, int height, const MapStyle &style,
                                  bool farVersions) const {
    if (mMesh.indexCount == 0 || !(style.roadMinWidthPx > 0.0f)) return 0;
    const float perPx = metresPerPxAt1M(camera, height);
    // The runs a frame needs: in view, and reaching beyond where their class's surface is
    // twice the minimum wide (the shader's fade: nearer, every vertex of the run is culled).
    const Frustum frustum = frustumPlanes(camera.viewProjection(double(width) / height));
    // Each run at the coarsest version within a pixel where it comes nearest the eye; the
    // spans by class (minor first, as stored), then by version, so that neighbours merge.
    struct Chosen {
        int roadClass;
        std::size_t version;
        Span span;
    };
    std::vector<Chosen> chosen;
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
        const glm::dvec3 lo(r.box[0], r.box[1], r.box[2]), hi(r.box[3], r.box[4], r.box[5]);
        const double pixelM =
            glm::distance(camera.eyeEnu, glm::clamp(camera.eyeEnu, lo, hi)) * double(perPx);
        std::size_t v = 0;
        while (farVersions && v + 1 < r.versions.size() && double(mToleranceM[v + 1]) <= pixelM)
            ++v;
        chosen.push_back({r.roadClass, v, r.versions[v]});
        triangles += r.versions[v].count / 3;
    }
    std::stable_sort(chosen.begin(), chosen.end(), [](const Chosen &a, const Chosen &b) {
        return std::tie(a.roadClass, a.version) < std::tie(b.roadClass, b.version);
    });
    std::vector<Span> spans;
    for (const Chosen &c : chosen) {
        if (c.span.count == 0) continue;
        if (!spans.empty() && spans.back().first + spans.back().count == c.span.first)
            spans.back().count += c.span.count;
        else
            spans.push_back(c.span);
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

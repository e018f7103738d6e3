// SPDX-License-Identifier: MIT
// One pack's frame in its parts: the passes before it, the ground, the scene, the overlay. A
// pack alone runs them in turn (renderColour); several packs interleave them (MapPacks.cpp).
#include "render/MapRendererImpl.h"

namespace loamap {

FrameStats MapRenderer::Impl::renderColour(int width, int height) {
    Frame f = renderScene(width, height, true, true);
    gatherLabels(f, width, height);
    LabelLayer *const one = labels.get();
    LabelLayer::placeTogether({&one, 1}, labelExtras());
    renderOverlay(f, width, height);
    LOAMAP_GL_CHECK("MapRenderer::render");
    return f.stats;
}

MapRenderer::Impl::Frame MapRenderer::Impl::renderScene(int width, int height, bool first,
                                                        bool beyond) {
    Frame f = beginScene(width, height, first);
    drawGround(f, beyond ? GroundPass::Part::All : GroundPass::Part::Inside);
    drawSceneBody(f, width, height);
    return f;
}

MapRenderer::Impl::Frame MapRenderer::Impl::beginScene(int width, int height, bool first) {
    Frame f = prepare(width, height, true);
    draping = options.terrain.drape && options.terrain.mode == TerrainMode::Stepped &&
              !f.terrain.empty() && !f.city.empty(); // terrain alone: nothing to drape
    if (draping) renderDrape(f, width, height);
    renderShadows(f, width, height);
    bindViewFrame(f, width, height);
    if (first) {
        gl::beginOpaqueFrame(width, height, options.style.clearColor);
        drawSky(f.bend, width, height);
    } else {
        gl::continueOpaqueFrame(width, height);
    }
    return f;
}

void MapRenderer::Impl::gatherCity(Frame &f, const Frustum &frustum, int height, bool colour) {
    const pack::Manifest &m = pack->manifest();
    // A tile draws the coarsest of its versions that strays at most a pixel where it comes
    // nearest the eye; with feature runs, each feature the coarsest within a pixel where that
    // feature comes nearest, and each landmark its own.
    const double pixelPerM =
        options.loa.farVersions ? 2.0 * std::tan(glm::radians(camera.fovYDeg) / 2.0) / height : 0.0;
    const glm::dvec3 eye = camera.eyeEnu;
    const auto errorAt = [&](const glm::dvec3 &lo, const glm::dvec3 &hi) {
        return glm::distance(eye, glm::clamp(eye, lo, hi)) * pixelPerM;
    };
    // A road surface under the minimum width on screen, whose line covers it opaque, is left
    // to the line in a colour frame (the id pass picks the surface): unless stepped terrain
    // paints the roads, a lens may cut it or a landmark's zone moves it (the line stays put).
    const float linePx = options.style.roadMinWidthPx;
    const bool linesCover = colour && !roadLines.empty() && linePx > 0.0f &&
                            !(options.terrain.drape &&
                              options.terrain.mode == TerrainMode::Stepped && !terrainLod->empty());
    const auto covered = [&](std::uint32_t id, float widthM, double e) {
        if (!(widthM > 0.0f) || id >= lineCoverM.size() || !(lineCoverM[id] > 0.0f)) return false;
        if (double(std::max(widthM, lineCoverM[id])) > double(linePx) * e) return false;
        const float *d = deform->texel(id);
        return d[0] == 0.0f && d[1] == 0.0f && d[2] == 1.0f;
    };
    for (const loa::CityTile &t :
         loa::cityTilesInView(m, options.loa, reference(), frustum, f.bend, f.lenses)) {
        if (cache->hasFailed(t.tile)) continue;
        ++f.stats.tilesNeeded;
        const GpuTile *g = cache->request(t.tile, frame);
        if (!g) continue;
        const auto &b = m.tiles[t.tile].boundsM;
        const TileVersion &v =
            g->version(errorAt(glm::dvec3(b[0], b[1], b[2]), glm::dvec3(b[3], b[4], b[5])));
        CityDraw d{t.tile, m.tiles[t.tile].loa, m.tiles[t.tile].lastLoa, t.nearM, t.farM, g, v.runs,
                   v.range};
        const std::vector<FeatureRun> &own = g->versions.front().runs;
        std::size_t coarser = 1; // the versions chosen feature by feature
        while (coarser < g->versions.size() && !g->versions[coarser].fromOwn.empty())
            ++coarser;
        // A feature can take a coarser version only where the tile's farthest corner could.
        double farthestM = 0.0;
        for (int c = 0; c < 8; ++c)
            farthestM = std::max(farthestM,
                                 glm::distance(eye, glm::dvec3(b[c & 1 ? 3 : 0], b[c & 2 ? 4 : 1],
                                                               b[c & 4 ? 5 : 2])));
        if (coarser > 1 && !own.empty() && g->versions[1].toleranceM <= farthestM * pixelPerM) {
            std::vector<FeatureRun> &runs = f.cityRuns.emplace_back();
            runs.reserve(own.size());
            const std::vector<float> &widths = g->versions.front().lineWidthM;
            const bool cover = linesCover && !widths.empty() && !loa::tileMeetsRegions(b, f.lenses);
            for (std::size_t i = 0; i < own.size(); ++i) {
                const std::uint32_t id = own[i].feature;
                std::size_t k = 0;
                // Landmarks keep their own outline (enhanced, they are what the eye looks for).
                if (id < features->idCount() &&
                    features->kind(id) != std::uint8_t(pack::FeatureKind::Landmark)) {
                    const auto &fb = features->bounds(id);
                    const double e = errorAt(glm::dvec3(fb[0], fb[1], features->ground(id)),
                                             glm::dvec3(fb[2], fb[3], features->top(id)));
                    while (k + 1 < coarser && g->versions[k + 1].toleranceM <= e)
                        ++k;
                    if (cover && covered(id, widths[i], e)) continue;
                }
                if (k == 0) {
                    runs.push_back(own[i]);
                } else if (const std::uint32_t r = g->versions[k].fromOwn[i];
                           r != TileVersion::kNoRun) {
                    runs.push_back(g->versions[k].runs[r]);
                } // else within the tolerance of nothing there
            }
            d.runs = runs;
        }
        f.city.push_back(d);
    }
}

void MapRenderer::Impl::drawGround(Frame &f, GroundPass::Part part, const GroundPass *pass) {
    if (!pass) pass = ground.get();
    if (!pass || !options.style.ground) return;
    const unsigned without = leftOut(options, f.bend.active(), false);
    f.stats.triangles +=
        pass->draw({programs.groundInside(without), programs.groundBeyond(without)},
                   options.style.kindColours[std::size_t(pack::FeatureKind::Ground)],
                   options.style.kindColours[std::size_t(pack::FeatureKind::Water)],
                   options.style.clearColor, part, f.bend.active());
    f.stats.drawCalls++;
}

void MapRenderer::Impl::drawSceneBody(Frame &f, int width, int height) {
    terrainPass.draw(programs.terrain, f.terrain, pack->manifest().terrain, options.terrain,
                     options.style, f.stats, draping ? &drape : nullptr);
    const unsigned without = leftOut(options, f.bend.active(), lenses->size() > 0);
    drawCity({programs.cityPlain(without), programs.cityCut(without),
              without & kWithoutLenses ? &programs.cityFloor(without) : nullptr},
             std::move(f.city), pack->manifest(), options.loa,
             cityInputs(draping ? ~drapedKinds() : ~0u),
             {features.get(), reference(), f.snap, f.lenses,
              f.lensWeights ? &*f.lensWeights : nullptr, f.bend},
             f.stats);
    // Roads at their minimum width; on stepped terrain they are painted on the steps.
    if (!roadLines.empty() && options.style.roadMinWidthPx > 0.0f && !draping) {
        f.stats.triangles += roadLines.draw(programs.roadLines, camera, f.bend, width, height,
                                            options.style, options.loa.farVersions);
        f.stats.drawCalls++;
    }
}

void MapRenderer::Impl::gatherLabels(const Frame &f, int width, int height) {
    labels->gather(camera, f.bend, width, height, options.labels, appTimeS, landmarks.active(),
                   terrainPass.contourAnchors());
}

LabelExtras MapRenderer::Impl::labelExtras() const {
    return {markerCandidates, true, layers.empty() ? std::span<const pack::Notice>() : notices};
}

void MapRenderer::Impl::renderOverlay(Frame &f, int width, int height) {
    if (!route.pass().empty()) {
        const RouteProgress progress = routeTrack.progress();
        const float schematic =
            choremeWeight(pack->manifest().loas, options.route, camera.distanceM());
        if (schematic < 1.0f) {
            f.stats.triangles +=
                route.pass().draw(programs.route, camera, height, options.route,
                                  progress.valid ? progress.travelledM : -1.0, 1.0f - schematic);
            f.stats.drawCalls += 2;
        }
        if (schematic > 0.0f && !route.choremePass().empty()) {
            f.stats.triangles += route.choremePass().draw(programs.route, camera, height,
                                                          options.route, -1.0, schematic);
            f.stats.drawCalls += 2;
        }
    }
    if (shownLocation.valid) {
        f.stats.triangles += puck.draw(programs.puck, camera, height, shownLocation, shownGroundZ,
                                       options.labels.devicePixelRatio);
        f.stats.drawCalls += shownLocation.accuracyM > 0.0 ? 3 : 2;
    }
    labels->draw(programs.label, programs.marker, width, height, options.labels,
                 f.stats); // last, in screen space
}

} // namespace loamap

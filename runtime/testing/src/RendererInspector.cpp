// SPDX-License-Identifier: MIT
#include "loa/LoaSelection.h"
#include "render/MapRendererImpl.h"

#include <loamap/Names.h>
#include <loamap/testing/RendererInspector.h>

#include <chrono>
#include <thread>

namespace loamap::testing {

namespace {

// Frames into the framebuffer bound now until `done(stats)`, at most `maxFrames`; the decode
// workers get a millisecond after each incomplete frame.
template <typename Done>
FrameStats renderUntil(MapRenderer &map, int width, int height, int maxFrames, Done done) {
    FrameStats st;
    const GLuint fbo = gl::boundFramebuffer();
    for (int i = 0; i < maxFrames; ++i) {
        gl::bindFramebuffer(fbo);
        st = map.render(width, height);
        if (done(st)) break;
        if (!st.complete) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return st;
}

} // namespace

FrameStats RendererInspector::renderComplete(int width, int height, int maxFrames) {
    return renderUntil(mMap, width, height, maxFrames, [&](const FrameStats &st) {
        return st.complete && !mMap.mImpl->cache->busy();
    });
}

FrameStats RendererInspector::renderSettled(int width, int height, int maxFrames) {
    return renderUntil(mMap, width, height, maxFrames,
                       [](const FrameStats &st) { return st.settled; });
}

std::vector<std::uint8_t> RendererInspector::renderIds(int width, int height) {
    mMap.mImpl->renderIdPass(width, height);
    return mMap.mImpl->idPass.readAll();
}

std::array<float, 4> RendererInspector::loaRange(std::uint32_t loa) const {
    return loa::rangeOf(mMap.mImpl->pack->manifest(), mMap.mImpl->options.loa, loa);
}

std::array<float, 4> RendererInspector::deformation(std::uint32_t id, std::uint32_t pack) const {
    const auto &layers = mMap.mImpl->layers;
    const MapRenderer::Impl &d =
        pack > 0 && pack <= layers.size() ? *layers[pack - 1].map->mImpl : *mMap.mImpl;
    if (!d.deform || id >= d.features->idCount()) return {0.0f, 0.0f, 1.0f, 0.0f};
    const float *t = d.deform->texel(id);
    return {t[0], t[1], t[2], t[3]};
}

float RendererInspector::contribution(const std::array<float, 4> &range, float distanceM) {
    return loa::contribution(range, distanceM);
}

const std::vector<LandmarkState> &
RendererInspector::activeLandmarks(std::uint32_t pack) const noexcept {
    const auto &layers = mMap.mImpl->layers;
    if (pack > 0 && pack <= layers.size()) return layers[pack - 1].map->mImpl->ownLandmarks;
    return mMap.mImpl->ownLandmarks;
}

std::vector<DrawnLabel> RendererInspector::drawnLabels() const {
    std::vector<DrawnLabel> out;
    for (const PlacedLabel &p : mMap.mImpl->labels->frame().labels) {
        DrawnLabel d{};
        d.label = p.label, d.text = p.text, d.kind = p.kind, d.bboxPx = p.bboxPx;
        d.glyphsPx = p.glyphBoxesPx, d.opacity = p.opacity;
        for (float a : p.glyphAnglesRad)
            d.glyphAnglesDeg.push_back(a * 57.29577951308232f);
        d.kindName = p.marker != kNoIndex ? "marker" : std::string(nameOf(p.kind));
        d.poi = p.poi, d.marker = p.marker, d.iconPx = p.iconPx;
        if (p.poi != kNoIndex)
            d.category = std::string(pack::poiCategoryName(mMap.manifest().pois[p.poi].category));
        out.push_back(std::move(d));
    }
    for (std::uint32_t k = 0; k < mMap.mImpl->layers.size(); ++k)
        for (DrawnLabel &d : RendererInspector(*mMap.mImpl->layers[k].map).drawnLabels()) {
            d.pack = k + 1;
            out.push_back(std::move(d));
        }
    return out;
}

std::uint64_t RendererInspector::drapeRenders() const { return mMap.mImpl->drapeRenders; }
std::uint64_t RendererInspector::shadowRenders() const { return mMap.mImpl->shadowRenders; }

std::array<float, 4> RendererInspector::attributionPx() const {
    return mMap.mImpl->labels->frame().attributionPx;
}

Bend RendererInspector::currentBend(std::uint32_t pack) const {
    const auto &layers = mMap.mImpl->layers;
    if (pack > 0 && pack <= layers.size()) return layers[pack - 1].map->mImpl->bend();
    return mMap.mImpl->bend();
}

glm::dvec3 RendererInspector::loaReference() const { return mMap.mImpl->reference(); }

} // namespace loamap::testing

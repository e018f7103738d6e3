// SPDX-License-Identifier: MIT
// Several packs in one map: the first pack's renderer draws the frame, each other pack has a
// renderer of its own, drawn from the same camera carried into its local frame (through the
// geodetic position, so float positions stay relative to each pack's nearby origin). Every
// pack's scene shares the one depth buffer; the overlays (route, position, labels) come after
// all scenes. Neighbouring packs of one region join without a gap: `loamap-pack --bbox` gives a
// building to the box holding its centre, and clips roads and areas to the box.
#include "render/MapRendererImpl.h"

#include <loamap/Geodesy.h>
#include <loamap/MapRenderer.h>

namespace loamap {

glm::dvec3 MapRenderer::Impl::toLayer(const pack::Manifest &layer, glm::dvec3 p) const {
    const pack::Origin &a = pack->manifest().origin, &b = layer.origin;
    const glm::dvec3 g = enuToGeodetic(a.latDeg, a.lonDeg, a.heightM, p);
    return geodeticToEnu(b.latDeg, b.lonDeg, b.heightM, g.x, g.y, g.z);
}

void MapRenderer::Impl::carryCamera(Impl &d) const {
    const pack::Manifest &m = d.pack->manifest();
    Camera c = camera;
    c.eyeEnu = toLayer(m, camera.eyeEnu);
    c.targetEnu = toLayer(m, camera.targetEnu);
    c.upEnu = glm::normalize(toLayer(m, camera.eyeEnu + camera.upEnu) - c.eyeEnu);
    d.camera = c;
    d.appTimeS = appTimeS;
}

bool MapRenderer::Impl::drawLayerIds(int width, int height) {
    bool complete = true;
    for (std::size_t k = 0; k < layers.size(); ++k) {
        Impl &d = *layers[k].map->mImpl;
        carryCamera(d);
        Frame f = d.prepare(width, height, false);
        gl::continueOpaqueFrame(width, height);
        d.drawIds(f, int(k + 1));
        complete = complete && f.stats.complete;
    }
    return complete;
}

FrameStats MapRenderer::Impl::renderLayers(int width, int height) {
    // Every pack's passes first (each binds its own targets), then the land beyond every
    // extent, every grid over it, every scene (one depth buffer), every overlay.
    std::vector<Impl *> all{this};
    for (Layer &l : layers) {
        Impl &d = *l.map->mImpl;
        carryCamera(d);
        all.push_back(&d);
    }
    std::vector<Frame> frames;
    for (std::size_t i = 0; i < all.size(); ++i)
        frames.push_back(all[i]->beginScene(width, height, i == 0));
    gl::continueOpaqueFrame(width, height);
    for (const GroundPass::Part part : {GroundPass::Part::Beyond, GroundPass::Part::Inside})
        for (std::size_t i = 0; i < all.size(); ++i) {
            all[i]->bindViewFrame(frames[i], width, height);
            all[i]->drawGround(frames[i], part);
        }
    for (std::size_t i = 0; i < all.size(); ++i) {
        all[i]->bindViewFrame(frames[i], width, height);
        all[i]->drawSceneBody(frames[i], height);
    }
    for (std::size_t i = 0; i < all.size(); ++i) {
        all[i]->bindViewFrame(frames[i], width, height);
        all[i]->renderOverlay(frames[i], width, height);
    }
    FrameStats st = frames[0].stats;
    layersSettled = true;
    for (std::size_t i = 1; i < all.size(); ++i) {
        Impl &d = *all[i];
        const FrameStats &s = frames[i].stats;
        st.tilesNeeded += s.tilesNeeded, st.tilesResident += s.tilesResident;
        st.tilesFailed += s.tilesFailed, st.tilesEvicted += s.tilesEvicted;
        st.tilesDecoded += s.tilesDecoded;
        st.gpuBytes += s.gpuBytes, st.cpuBytes += s.cpuBytes;
        st.drawCalls += s.drawCalls, st.triangles += s.triangles;
        st.activeLandmarks += s.activeLandmarks;
        st.complete = st.complete && s.complete;
        d.lastSettled = d.settled(s);
        layersSettled = layersSettled && d.lastSettled;
    }
    LOAMAP_GL_CHECK("MapRenderer::render (several packs)");
    return st;
}

Result<std::uint32_t> MapRenderer::addPack(std::shared_ptr<const pack::PackReader> pack) {
    if (!pack) return fail(ErrorCode::InvalidArgument, "no pack");
    if (mImpl->contextLost)
        return fail(ErrorCode::Environment, "the GL context is lost: add packs once it is back");
    auto made = MapRenderer::create(std::move(pack), Impl::layerOptions(mImpl->options));
    if (!made) return tl::unexpected(made.error());
    Impl::Layer l;
    l.id = mImpl->nextLayerId++;
    l.map = std::move(*made);
    if (auto &cb = mImpl->cache->errorCallback()) l.map->setTileErrorCallback(cb);
    mImpl->layers.push_back(std::move(l));
    mImpl->dirty = true, ++mImpl->inputsVersion;
    return mImpl->layers.back().id;
}

bool MapRenderer::removePack(std::uint32_t id) {
    auto &ls = mImpl->layers;
    const auto it =
        std::find_if(ls.begin(), ls.end(), [&](const Impl::Layer &l) { return l.id == id; });
    if (it == ls.end()) return false;
    {
        std::optional<gl::ContextLostScope> gone; // its GL objects, without GL when lost
        if (mImpl->contextLost) gone.emplace();
        ls.erase(it);
    }
    mImpl->dirty = true, ++mImpl->inputsVersion;
    return true;
}

std::size_t MapRenderer::packCount() const noexcept { return 1 + mImpl->layers.size(); }

std::vector<std::shared_ptr<const pack::PackReader>> MapRenderer::packs() const {
    std::vector<std::shared_ptr<const pack::PackReader>> out{mImpl->pack};
    for (const Impl::Layer &l : mImpl->layers)
        out.push_back(l.map->mImpl->pack);
    return out;
}

void MapRenderer::Impl::forEachLayer(const std::function<void(MapRenderer &)> &f) {
    for (Layer &l : layers)
        f(*l.map);
}

} // namespace loamap

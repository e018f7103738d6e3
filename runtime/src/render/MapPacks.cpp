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

#include <cmath>
#include <unordered_map>

namespace loamap {

glm::dvec3 MapRenderer::Impl::toLayer(const pack::Manifest &layer, glm::dvec3 p) const {
    const pack::Origin &a = pack->manifest().origin, &b = layer.origin;
    const glm::dvec3 g = enuToGeodetic(a.latDeg, a.lonDeg, a.heightM, p);
    return geodeticToEnu(b.latDeg, b.lonDeg, b.heightM, g.x, g.y, g.z);
}

namespace {

// Feature ids are 24-bit: a joint table tells packs apart by the bits above.
constexpr unsigned kPackShift = 24;

} // namespace

void MapRenderer::Impl::evaluateLandmarks(const Frustum &frustum, bool advance) {
    const auto keepOwn = [&] {
        ownLandmarks.clear();
        for (const LandmarkState &l : landmarks.active())
            if (l.featureId >> kPackShift == 0) ownLandmarks.push_back(l);
    };
    if (carriedLandmarks) { // a layer: the first pack chose (render order: it prepares first)
        landmarks.assign(*carriedLandmarks);
        keepOwn();
        return;
    }
    // The cages know every pack's roads (refreshCages): they confine every pack's landmarks.
    auto confine = confineLandmarks();
    if (layers.empty()) {
        landmarks.evaluate(table.landmarks, options.landmarks, camera.eyeEnu, frustum, advance,
                           table.groundM, confine);
        keepOwn();
        return;
    }
    // One table of every pack's landmarks in this pack's frame: MaxLM counts them all, and the
    // repulsion keeps enlarged landmarks on both sides of a cut apart.
    LandmarkTable joint = table;
    joint.groundM.resize(joint.landmarks.size(), 0.0f);
    for (std::size_t k = 0; k < layers.size(); ++k) {
        const Impl &d = *layers[k].map->mImpl;
        for (std::size_t i = 0; i < d.table.landmarks.size(); ++i) {
            pack::Landmark l = d.table.landmarks[i];
            const glm::dvec3 c =
                fromLayer(d.pack->manifest(), glm::dvec3(l.centroidM[0], l.centroidM[1], 0.0));
            l.centroidM = {float(c.x), float(c.y)};
            l.featureId += layers[k].slot << kPackShift; // stable while the layer lives
            joint.landmarks.push_back(l);
            joint.groundM.push_back(i < d.table.groundM.size() ? d.table.groundM[i] : 0.0f);
        }
    }
    landmarks.evaluate(joint.landmarks, options.landmarks, camera.eyeEnu, frustum, advance,
                       joint.groundM, confine);
    // Every pack all of them, carried into its frame: its own untagged, the first pack's
    // tagged with the pack's slot (which no other landmark of its list carries), the others
    // keep theirs. This pack keeps the joint list as it is (its own are untagged).
    keepOwn();
    for (Layer &l : layers) {
        Impl &d = *l.map->mImpl;
        std::vector<LandmarkState> all;
        for (const LandmarkState &a : landmarks.active()) {
            LandmarkState b = a;
            const std::uint32_t slot = a.featureId >> kPackShift;
            if (slot == l.slot) b.featureId &= (1u << kPackShift) - 1u;
            if (slot == 0) b.featureId |= l.slot << kPackShift;
            const glm::dvec3 c = toLayer(d.pack->manifest(), glm::dvec3(a.centreEnu, 0.0));
            const glm::dvec3 moved =
                toLayer(d.pack->manifest(), glm::dvec3(a.centreEnu + a.offsetM, 0.0));
            b.centreEnu = glm::vec2(c);
            b.offsetM = glm::vec2(moved - c);
            all.push_back(b);
        }
        d.carriedLandmarks = std::move(all);
    }
}

void MapRenderer::Impl::carryCamera(Impl &d) const {
    const pack::Manifest &m = d.pack->manifest();
    Camera c = camera;
    c.eyeEnu = toLayer(m, camera.eyeEnu);
    c.targetEnu = toLayer(m, camera.targetEnu);
    c.upEnu = glm::normalize(toLayer(m, camera.eyeEnu + camera.upEnu) - c.eyeEnu);
    d.camera = c;
    d.appTimeS = appTimeS;
    // The same lenses and user position, in the layer's frame.
    const auto at = [&](glm::dvec2 p) { return glm::dvec2(toLayer(m, glm::dvec3(p, 0.0))); };
    d.lenses->mirror(*lenses, at);
    ShownLocation s = locationTrack.at(now());
    if (s.valid) s.positionM = at(s.positionM);
    d.carriedLocation = s;
    Bend b = bend(); // the same bend (it depends on the extent: the first pack's is the frame's)
    const glm::dvec3 o = toLayer(m, b.originEnu);
    const glm::dvec3 ahead = toLayer(m, b.originEnu + b.forwardEnu) - o;
    b.originEnu = glm::dvec3(o.x, o.y, 0.0);
    b.forwardEnu = glm::normalize(glm::dvec3(ahead.x, ahead.y, 0.0));
    d.carriedBend = b;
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
    // The land beyond as the whole region's pack draws it: one ring about the box around
    // every extent, fading from that box (each pack's own rings, fading from its own box,
    // would cross beyond the cut). Each pack's own only where the boxes leave gaps in it.
    const GroundPass *beyond = joinedBeyond();
    for (std::size_t i = 0; i < all.size() && !(beyond && joinedCovered); ++i) {
        all[i]->bindViewFrame(frames[i], width, height);
        all[i]->drawGround(frames[i], GroundPass::Part::Beyond);
    }
    if (beyond) {
        bindViewFrame(frames[0], width, height);
        drawGround(frames[0], GroundPass::Part::Beyond, beyond);
    }
    for (std::size_t i = 0; i < all.size(); ++i) {
        all[i]->bindViewFrame(frames[i], width, height);
        all[i]->drawGround(frames[i], GroundPass::Part::Inside);
    }
    for (std::size_t i = 0; i < all.size(); ++i) {
        all[i]->bindViewFrame(frames[i], width, height);
        all[i]->drawSceneBody(frames[i], width, height);
    }
    // One placement across the packs (the first pack's markers and corner first, then every
    // pack's labels in one priority order), so none overlap at a cut and a pack's minor
    // labels never keep another's major ones off the screen.
    std::vector<LabelLayer *> placing;
    for (std::size_t i = 0; i < all.size(); ++i) {
        all[i]->gatherLabels(frames[i], width, height);
        placing.push_back(all[i]->labels.get());
    }
    LabelLayer::placeTogether(placing, labelExtras());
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
    const MapOptions o = mImpl->layerOptions(mImpl->options, pack->manifest());
    auto made = MapRenderer::create(std::move(pack), o);
    if (!made) return tl::unexpected(made.error());
    Impl::Layer l;
    l.id = mImpl->nextLayerId++;
    for (l.slot = 1; l.slot < 256; ++l.slot) // the smallest free: a joint landmark table's tag
        if (std::none_of(mImpl->layers.begin(), mImpl->layers.end(),
                         [&](const Impl::Layer &x) { return x.slot == l.slot; }))
            break;
    if (l.slot == 256) return fail(ErrorCode::InvalidArgument, "a map shows at most 256 packs");
    l.map = std::move(*made);
    if (auto &cb = mImpl->cache->errorCallback()) l.map->setTileErrorCallback(cb);
    mImpl->layers.push_back(std::move(l));
    mImpl->joined.reset(), mImpl->joinedGround.reset();
    mImpl->refreshCages();
    mImpl->refreshNotices();
    mImpl->carryRoute();
    mImpl->dirty = true, ++mImpl->inputsVersion;
    return mImpl->layers.back().id;
}

Result<void> MapRenderer::replacePack(std::uint32_t id,
                                      std::shared_ptr<const pack::PackReader> pack) {
    auto &ls = mImpl->layers;
    const auto it =
        std::find_if(ls.begin(), ls.end(), [&](const Impl::Layer &l) { return l.id == id; });
    if (it == ls.end()) return fail(ErrorCode::InvalidArgument, "no pack was added with this id");
    if (!pack) return fail(ErrorCode::InvalidArgument, "no pack");
    if (mImpl->contextLost)
        return fail(ErrorCode::Environment,
                    "the GL context is lost: replace packs once it is back");
    const MapOptions o = mImpl->layerOptions(mImpl->options, pack->manifest());
    auto made = MapRenderer::create(std::move(pack), o);
    if (!made) return tl::unexpected(made.error());
    if (auto &cb = mImpl->cache->errorCallback()) (*made)->setTileErrorCallback(cb);
    it->map = std::move(*made); // between frames: no frame shows a mix of the two
    mImpl->joined.reset(), mImpl->joinedGround.reset();
    mImpl->refreshCages();
    mImpl->refreshNotices();
    mImpl->carryRoute();
    mImpl->dirty = true, ++mImpl->inputsVersion;
    return {};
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
        mImpl->joinedGround.reset();
    }
    mImpl->joined.reset();
    mImpl->refreshCages();
    mImpl->refreshNotices();
    mImpl->dirty = true, ++mImpl->inputsVersion;
    return true;
}

const pack::RoadNetwork &MapRenderer::Impl::network() const {
    if (layers.empty()) return pack->manifest().roads;
    if (joined) return *joined;
    // Nodes within this distance of one another are one (the packer keeps the segments across a
    // cut in both packs; their nodes meet here up to the 50 cm grid and the frames' floats).
    constexpr double kMergeM = 1.0;
    auto net = std::make_unique<pack::RoadNetwork>(pack->manifest().roads);
    std::unordered_map<std::int64_t, std::vector<std::uint32_t>> grid;
    const auto cell = [](double v) { return std::int64_t(std::floor(v / kMergeM)); };
    const auto key = [](std::int64_t x, std::int64_t y) { return x * 73856093 ^ y * 19349663; };
    for (std::uint32_t i = 0; i < net->nodesM.size(); ++i)
        grid[key(cell(net->nodesM[i][0]), cell(net->nodesM[i][1]))].push_back(i);
    const bool heights = !net->nodeHeightsM.empty();
    for (const Layer &l : layers) {
        const pack::Manifest &m = l.map->mImpl->pack->manifest();
        const pack::RoadNetwork &n = m.roads;
        std::vector<std::uint32_t> number(n.nodesM.size());
        for (std::size_t i = 0; i < n.nodesM.size(); ++i) {
            const double h = i < n.nodeHeightsM.size() ? n.nodeHeightsM[i] : 0.0;
            const glm::dvec3 p = fromLayer(m, glm::dvec3(n.nodesM[i][0], n.nodesM[i][1], h));
            std::optional<std::uint32_t> same;
            for (std::int64_t dy = -1; dy <= 1 && !same; ++dy)
                for (std::int64_t dx = -1; dx <= 1 && !same; ++dx)
                    if (auto it = grid.find(key(cell(p.x) + dx, cell(p.y) + dy)); it != grid.end())
                        for (const std::uint32_t k : it->second)
                            if (std::hypot(net->nodesM[k][0] - p.x, net->nodesM[k][1] - p.y) <=
                                kMergeM)
                                same = k;
            if (!same) {
                same = std::uint32_t(net->nodesM.size());
                net->nodesM.push_back({float(p.x), float(p.y)});
                if (heights) net->nodeHeightsM.push_back(float(p.z));
                grid[key(cell(p.x), cell(p.y))].push_back(*same);
            }
            number[i] = *same;
        }
        for (pack::NetworkRoad r : n.roads) {
            for (std::uint32_t &k : r.nodes)
                k = k < number.size() ? number[k] : 0;
            net->roads.push_back(std::move(r));
        }
    }
    joined = std::move(net);
    return *joined;
}

glm::dvec3 MapRenderer::Impl::fromLayer(const pack::Manifest &layer, glm::dvec3 p) const {
    const pack::Origin &a = pack->manifest().origin, &b = layer.origin;
    const glm::dvec3 g = enuToGeodetic(b.latDeg, b.lonDeg, b.heightM, p);
    return geodeticToEnu(a.latDeg, a.lonDeg, a.heightM, g.x, g.y, g.z);
}

std::vector<std::uint32_t> MapRenderer::Impl::groundTiles() const {
    std::vector<std::uint32_t> all = lastTerrain;
    for (const Layer &l : layers) {
        all.push_back(0xFFFFFFFFu); // between packs
        const std::vector<std::uint32_t> &t = l.map->mImpl->lastTerrain;
        all.insert(all.end(), t.begin(), t.end());
    }
    return all;
}

std::array<double, 4> MapRenderer::Impl::boundsFromLayer(const pack::Manifest &layer,
                                                         const std::array<double, 4> &b) const {
    std::array<double, 4> u{1e300, 1e300, -1e300, -1e300};
    for (const glm::dvec2 c : {glm::dvec2(b[0], b[1]), glm::dvec2(b[2], b[1]),
                               glm::dvec2(b[0], b[3]), glm::dvec2(b[2], b[3])}) {
        const glm::dvec3 p = fromLayer(layer, glm::dvec3(c, 0.0));
        u = {std::min(u[0], p.x), std::min(u[1], p.y), std::max(u[2], p.x), std::max(u[3], p.y)};
    }
    return u;
}

const GroundPass *MapRenderer::Impl::joinedBeyond() {
    if (!ground) return nullptr;
    if (joinedGround) return joinedGround.get();
    const std::array<double, 4> u = unionBounds();
    std::vector<PackEdge> edges{{pack->manifest().origin.boundsM, &pack->manifest().edgeWater}};
    for (const Layer &l : layers) {
        const pack::Manifest &m = l.map->manifest();
        edges.push_back({boundsFromLayer(m, m.origin.boundsM), &m.edgeWater});
    }
    // Whether the boxes fill the joined one: every cell centre of a 16 x 16 grid over it lies
    // in one of them.
    joinedCovered = true;
    for (int k = 0; k < 256 && joinedCovered; ++k) {
        const double x = u[0] + (u[2] - u[0]) * ((k % 16) + 0.5) / 16.0,
                     y = u[1] + (u[3] - u[1]) * ((k / 16) + 0.5) / 16.0;
        joinedCovered = std::any_of(edges.begin(), edges.end(), [&](const PackEdge &e) {
            const auto &b = e.boundsM;
            return x >= b[0] && x <= b[2] && y >= b[1] && y <= b[3];
        });
    }
    joinedGround = std::make_unique<GroundPass>(u, joinedEdge(u, edges));
    return joinedGround.get();
}

std::array<double, 4> MapRenderer::Impl::unionBounds() const {
    std::array<double, 4> u = pack->manifest().origin.boundsM;
    for (const Layer &l : layers) {
        const pack::Manifest &m = l.map->mImpl->pack->manifest();
        const std::array<double, 4> b = boundsFromLayer(m, m.origin.boundsM);
        u = {std::min(u[0], b[0]), std::min(u[1], b[1]), std::max(u[2], b[2]),
             std::max(u[3], b[3])};
    }
    return u;
}

void MapRenderer::Impl::carryRoute() {
    for (Layer &l : layers) {
        const pack::Manifest &m = l.map->manifest();
        std::vector<glm::dvec2> points;
        for (const glm::dvec2 p : route.points())
            points.emplace_back(toLayer(m, glm::dvec3(p, 0.0)));
        l.map->mImpl->labels->setRoute(points); // its road names on the route rank first
    }
}

void MapRenderer::Impl::refreshNotices() {
    notices = pack->manifest().attribution;
    for (const Layer &l : layers)
        for (const pack::Notice &n : l.map->manifest().attribution)
            if (std::find(notices.begin(), notices.end(), n) == notices.end()) notices.push_back(n);
}

const pack::RoadNetwork &MapRenderer::roadNetwork() const { return mImpl->network(); }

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

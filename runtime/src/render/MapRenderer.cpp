// SPDX-License-Identifier: MIT
// The facade: owns one object per technique and runs them in frame order. Each technique
// lives in its own file (docs/architecture.md); nothing here calls GL directly.
#include "render/MapRendererImpl.h"
#include "render/RendererProbe.h"

#include <loamap/Geodesy.h>

#include <cmath>

namespace loamap {

namespace {
bool sameCamera(const Camera &a, const Camera &b) {
    return a.eyeEnu == b.eyeEnu && a.targetEnu == b.targetEnu && a.upEnu == b.upEnu &&
           a.fovYDeg == b.fovYDeg && a.nearM == b.nearM && a.farM == b.farM;
}
} // namespace

MapRenderer::MapRenderer(std::unique_ptr<Impl> impl) : mImpl(std::move(impl)) {}
MapRenderer::~MapRenderer() = default;

Result<std::unique_ptr<MapRenderer>>
MapRenderer::create(std::shared_ptr<const pack::PackReader> pack, const MapOptions &options) {
    if (!pack) return fail(ErrorCode::InvalidArgument, "no pack");
    if (pack->manifest().loas.size() > LOAMAP_MAX_LOAS)
        return fail(ErrorCode::Unsupported, "more than 16 LOAs", pack->path());
    if (auto ok = validateOptions(options, pack->manifest().loas.size(),
                                  pack->manifest().landmarks.size());
        !ok)
        return tl::unexpected(ok.error());
    auto impl = std::make_unique<Impl>();
    impl->pack = std::move(pack);
    const pack::Manifest &m = impl->pack->manifest();
    impl->features = std::make_unique<FeatureTable>(m);
    for (const pack::Landmark &l : m.landmarks)
        impl->landmarkGround.push_back(
            l.featureId < impl->features->idCount() ? impl->features->ground(l.featureId) : 0.0f);
    for (const pack::Feature &f : m.features)
        impl->cityTopM = std::max(impl->cityTopM, f.baseM + f.heightM);
    impl->cages = std::make_unique<LandmarkCages>(impl->pack->manifest().roads);
    impl->terrainLod = std::make_unique<TerrainLod>(m);
    impl->cache = std::make_unique<TileCache>(impl->pack, options.streaming.decodeThreads);
    // A lens decision reads a block's footprint disc: fields reach that far beyond a shape.
    double margin = 0.0;
    for (const pack::Feature &f : m.features)
        if (f.kind == pack::FeatureKind::Block)
            margin = std::max(margin, 0.5 * std::hypot(double(f.boundsM[2] - f.boundsM[0]),
                                                       double(f.boundsM[3] - f.boundsM[1])));
    impl->lenses = std::make_unique<LensStack>(m.loas.size(), margin);
    impl->labels = std::make_unique<LabelLayer>(m);
    if (auto built = impl->buildGl(); !built) return tl::unexpected(built.error());
    impl->options = options; // the initial view mode does not animate
    impl->refreshLandmarks();
    impl->cache->setBudgets(options.streaming.gpuBudgetBytes, options.streaming.cpuBudgetBytes);
    // Default camera frames the whole pack.
    const auto &b = m.origin.boundsM;
    impl->camera = Camera::lookAt(glm::dvec3(0.5 * (b[0] + b[2]), 0.5 * (b[1] + b[3]), 0.0),
                                  1.1 * std::max(b[2] - b[0], b[3] - b[1]), 50.0, 0.0);
    return std::unique_ptr<MapRenderer>(new MapRenderer(std::move(impl)));
}

Result<void> MapRenderer::setOptions(const MapOptions &o) {
    Impl &d = *mImpl;
    if (auto ok =
            validateOptions(o, d.pack->manifest().loas.size(), d.pack->manifest().landmarks.size());
        !ok)
        return ok;
    if (o.view.mode != d.options.view.mode)
        d.viewAnimation.start(d.bend(), d.now()); // animate from what is shown
    if (o.streaming.decodeThreads != d.options.streaming.decodeThreads) {
        std::optional<gl::ContextLostScope> gone; // the old tiles' names, without GL when lost
        if (d.contextLost) gone.emplace();
        // New decoders: the stepped meshes point at tiles of the old cache.
        d.terrainPass.releaseMeshes();
        auto callback = d.cache->errorCallback();
        d.cache = std::make_unique<TileCache>(d.pack, o.streaming.decodeThreads);
        d.cache->setErrorCallback(std::move(callback));
    }
    const bool routeChanged = o.route.corridor != d.options.route.corridor ||
                              o.route.corridorHalfWidthM != d.options.route.corridorHalfWidthM ||
                              o.route.destinationRadiusM != d.options.route.destinationRadiusM ||
                              o.route.corridorLoa != d.options.route.corridorLoa ||
                              o.route.corridorSoftM != d.options.route.corridorSoftM ||
                              o.route.corridorPriority != d.options.route.corridorPriority;
    d.options = o;
    d.dirty = true, ++d.inputsVersion;
    for (Impl::Layer &l : d.layers)
        if (auto ok = l.map->setOptions(d.layerOptions(o, l.map->manifest())); !ok) return ok;
    d.cache->setBudgets(o.streaming.gpuBudgetBytes, o.streaming.cpuBudgetBytes);
    d.refreshLandmarks();
    if (routeChanged) return d.route.refreshLenses(o.route, *d.lenses);
    return {};
}

Result<void> MapRenderer::setRoute(const std::vector<glm::dvec2> &pointsM) {
    Impl &d = *mImpl;
    pack::Origin extent = d.pack->manifest().origin; // every pack's, with several
    extent.boundsM = d.unionBounds();
    if (const std::string why = routeProblem(pointsM, extent); !why.empty())
        return fail(ErrorCode::InvalidArgument, why);
    const pack::RoadNetwork &roads = d.network();
    const std::vector<Maneuver> maneuvers = routeManeuvers(roads, pointsM);
    auto ok = d.route.set(pointsM, maneuvers, roads, d.options.route, *d.lenses);
    d.dirty = true, ++d.inputsVersion;
    d.refreshLandmarks();
    d.labels->setRoute(d.route.points());
    d.carryRoute();
    d.cages->setRoute(d.route.points());
    if (ok) d.routeTrack.setRoute(d.route.points(), maneuvers);
    return ok;
}

void MapRenderer::clearRoute() {
    mImpl->dirty = true, ++mImpl->inputsVersion;
    mImpl->route.clear(*mImpl->lenses);
    mImpl->refreshLandmarks();
    mImpl->labels->setRoute({});
    mImpl->carryRoute();
    mImpl->cages->setRoute({});
    mImpl->routeTrack.clear();
}

const std::vector<Maneuver> &MapRenderer::maneuvers() const noexcept {
    return mImpl->routeTrack.maneuvers();
}

Result<void> MapRenderer::setLocation(const Location &fix) {
    if (!(std::abs(fix.latDeg) <= 90.0) || !(std::abs(fix.lonDeg) <= 180.0))
        return fail(ErrorCode::InvalidArgument,
                    "location: latitude -90..90 and longitude -180..180 degrees");
    const pack::Origin &o = mImpl->pack->manifest().origin;
    return setLocationEnu(
        glm::dvec2(geodeticToEnu(o.latDeg, o.lonDeg, o.heightM, fix.latDeg, fix.lonDeg, o.heightM)),
        fix);
}

Result<void> MapRenderer::setLocationEnu(glm::dvec2 p, const Location &fix) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y))
        return fail(ErrorCode::InvalidArgument, "location: the position must be finite");
    Impl &d = *mImpl;
    Location f = fix;
    if (!std::isfinite(f.timeS)) f.timeS = d.now();
    d.locationTrack.fix(p, f);
    d.routeTrack.fix(p, f.accuracyM);
    d.dirty = true, ++d.inputsVersion;
    return {};
}

void MapRenderer::clearLocation() {
    mImpl->locationTrack.clear();
    mImpl->routeTrack.restart();
    mImpl->dirty = true, ++mImpl->inputsVersion;
}

ShownLocation MapRenderer::location() const { return mImpl->locationTrack.at(mImpl->now()); }

RouteProgress MapRenderer::routeProgress() const { return mImpl->routeTrack.progress(); }

const std::vector<glm::dvec2> &MapRenderer::route() const noexcept { return mImpl->route.points(); }
const ChoremeRoute &MapRenderer::choreme() const noexcept { return mImpl->route.choreme(); }

Result<LensId> MapRenderer::addLens(const GeneralizationLens &lens) {
    mImpl->dirty = true, ++mImpl->inputsVersion;
    return mImpl->lenses->add(lens);
}
Result<void> MapRenderer::updateLens(LensId id, const GeneralizationLens &lens) {
    mImpl->dirty = true, ++mImpl->inputsVersion;
    return mImpl->lenses->update(id, lens);
}
bool MapRenderer::removeLens(LensId id) {
    mImpl->dirty = true, ++mImpl->inputsVersion;
    mImpl->route.forgetLens(id);
    return mImpl->lenses->remove(id);
}
std::size_t MapRenderer::lensCount() const noexcept { return mImpl->lenses->size(); }

const MapOptions &MapRenderer::options() const noexcept { return mImpl->options; }
void MapRenderer::setCamera(const Camera &camera) {
    mImpl->dirty = mImpl->dirty || !sameCamera(camera, mImpl->camera);
    mImpl->camera = camera;
}
const Camera &MapRenderer::camera() const noexcept { return mImpl->camera; }
void MapRenderer::update(const Camera &camera, double timeS) {
    setCamera(camera);
    mImpl->appTimeS = timeS;
}
void MapRenderer::setTileErrorCallback(TileErrorCallback cb) {
    mImpl->forEachLayer([&](MapRenderer &l) { l.setTileErrorCallback(cb); });
    mImpl->cache->setErrorCallback(std::move(cb));
}
const pack::Manifest &MapRenderer::manifest() const noexcept { return mImpl->pack->manifest(); }

FrameStats MapRenderer::render(int width, int height) {
    Impl &d = *mImpl;
    if (d.contextLost) return {}; // not complete, not settled: the app draws again once back
    d.shownLocation = d.drawnLocation();
    if (d.shownLocation.valid) d.shownGroundZ = groundHeight(d.shownLocation.positionM);
    if (std::vector<std::uint32_t> tiles = d.groundTiles();
        d.markerGroundVersion != d.markersVersion || d.markerGroundTiles != tiles) {
        d.markerGroundVersion = d.markersVersion, d.markerGroundTiles = std::move(tiles);
        d.markerCandidates.clear();
        for (const Marker &m : d.markers)
            d.markerCandidates.push_back({m.id, glm::dvec3(m.positionM, groundHeight(m.positionM)),
                                          m.width, m.height, m.anchor, m.text, m.priority,
                                          m.alwaysOnTop});
    }
    FrameStats st =
        d.layers.empty() ? d.renderColour(width, height) : d.renderLayers(width, height);
    st.settled = d.settled(st) && (d.layers.empty() || d.layersSettled);
    d.lastSettled = st.settled;
    d.dirty = false;
    return st;
}

bool MapRenderer::needsFrame() const noexcept {
    return !mImpl->contextLost && (mImpl->dirty || !mImpl->lastSettled);
}

ViewProbe &MapRenderer::viewProbe() {
    if (!mImpl->probe)
        mImpl->probe = makeRendererProbe(*this, mImpl->landmarks, [d = mImpl.get()] {
            return d->layers.empty() ? d->pack->manifest().origin.boundsM : d->unionBounds();
        });
    return *mImpl->probe;
}

std::uint32_t MapRenderer::pick(int x, int y, int width, int height) {
    mImpl->pickedPack = 0;
    if (x < 0 || y < 0 || x >= width || y >= height || mImpl->contextLost) return 0;
    if (const ShownLocation s = mImpl->drawnLocation(); s.valid) {
        const glm::dvec3 at = viewProbe().toScreen(
            camera(), glm::dvec3(s.positionM, groundHeight(s.positionM)), {width, height});
        const double reach = 0.5 * kPuckSizePx * options().labels.devicePixelRatio;
        if (at.z <= 1.0 && glm::distance(glm::dvec2(at), glm::dvec2(x + 0.5, y + 0.5)) <= reach)
            return kPickLocation;
    }
    mImpl->renderIdPass(width, height);
    const auto [pack, id] = mImpl->idPass.packIdAt(x, y);
    mImpl->pickedPack = pack;
    return id;
}

} // namespace loamap

// SPDX-License-Identifier: MIT
// The facade: owns one object per technique and runs them in frame order. Each technique
// lives in its own file (docs/architecture.md); nothing here calls GL directly.
#include "gl/Draw.h"
#include "gl/GlCheck.h"
#include "labels/LabelLayer.h"
#include "landmarks/DeformationTexture.h"
#include "landmarks/LandmarkFrame.h"
#include "landmarks/LandmarkTable.h"
#include "lens/LensStack.h"
#include "loa/CityPass.h"
#include "loa/FeatureStatePass.h"
#include "loa/LoaSelection.h"
#include "loa/SnapAnimation.h"
#include "render/Culling.h"
#include "render/FrameUniforms.h"
#include "render/GroundPass.h"
#include "render/IdPass.h"
#include "render/MapPrograms.h"
#include "render/OptionsCheck.h"
#include "render/ViewAnimation.h"
#include "route/RouteOverlay.h"
#include "scene/FeatureTable.h"
#include "scene/TileCache.h"
#include "terrain/DrapeTexture.h"
#include "terrain/TerrainLod.h"
#include "terrain/TerrainPass.h"

#include <loamap/MapRenderer.h>
#include <loamap/Route.h>

#include <chrono>
#include <thread>

namespace loamap {

float MapRenderer::contribution(const std::array<float, 4> &r, float d) {
    return loa::contribution(r, d);
}

struct MapRenderer::Impl {
    std::shared_ptr<const pack::PackReader> pack;
    MapOptions options;
    Camera camera;
    MapPrograms programs;
    gl::UniformBlocks blocks;
    std::unique_ptr<TileCache> cache;
    std::unique_ptr<FeatureTable> features;
    std::unique_ptr<DeformationTexture> deform;
    std::unique_ptr<TerrainLod> terrainLod;
    LandmarkFrame landmarks;
    loa::SnapAnimation snapAnimation;
    float snap = 0.0f;                 // this frame's snap amount (picking repeats it)
    std::vector<float> landmarkGround; // ground height under each landmark (pack order)
    TerrainPass terrainPass;
    DrapeTexture drape;                 // stepped terrain: roads and areas from above
    std::unique_ptr<GroundPass> ground; // packs without terrain
    ViewAnimation viewAnimation;
    IdPass idPass;
    std::unique_ptr<LensStack> lenses;
    std::unique_ptr<FeatureStatePass> featureState;
    std::unique_ptr<LabelLayer> labels;
    RouteOverlay route;
    LandmarkTable table;    // what the frame selects landmarks from (task-adaptive)
    gl::VertexArray skyVao; // no attributes: the sky triangle comes from gl_VertexID
    std::uint64_t frame = 0;
    // The clock: update()'s time once an app drives it, else a monotonic clock.
    std::optional<double> appTimeS;
    std::chrono::steady_clock::time_point created = std::chrono::steady_clock::now();

    double now() const {
        if (appTimeS) return *appTimeS;
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - created).count();
    }
    Bend bend() const {
        return viewAnimation.bendAt(targetBend(camera, options.view), now(),
                                    options.view.transitionSeconds);
    }

    glm::dvec3 reference() const {
        if (options.loa.reference == LodReference::Eye) return camera.eyeEnu;
        return options.loa.focusEnu ? *options.loa.focusEnu : camera.targetEnu;
    }

    void refreshLandmarks() {
        table = taskLandmarks(pack->manifest().landmarks, landmarkGround, options.landmarks,
                              route.turns());
    }

    struct Frame {
        float snap = 0.0f;                      // 0 cross-fade .. 1 only the dominant LOA
        Bend bend;                              // the bend every pass of this frame uses
        std::vector<loa::LensRegion> lenses;    // where lenses change what is drawn
        std::optional<LensWeights> lensWeights; // per-feature cuts: the CPU twin
        std::vector<CityDraw> city;
        std::vector<TerrainPass::Tile> terrain;
        FrameStats stats;
    };

    // Everything a pass needs for the current camera. `advance`: a new frame (the frame counter
    // and the landmark displacement move on); picking passes false and changes no state but
    // tile residency.
    Frame prepare(int width, int height, bool advance) {
        Frame f;
        if (advance) ++frame;
        cache->uploadPending(frame, options.streaming.maxUploadsPerFrame);
        const double aspect = double(width) / height;
        const Frustum frustum = frustumPlanes(camera.viewProjection(aspect));
        const Bend bd = f.bend = bend();
        const pack::Manifest &m = pack->manifest();
        const glm::dvec3 ref = reference();
        const glm::dvec2 lookAt(camera.targetEnu);
        f.lenses = lenses->regions(lookAt);
        if (options.loa.lensCut == LensCut::Feature && lenses->size() > 0)
            f.lensWeights.emplace(lenses->placed(lookAt), *features);
        lensFields = &lenses->fields();
        blocks.setLenses(lenses->block(lookAt, options.loa.lensCut == LensCut::Fragment));
        landmarks.evaluate(table.landmarks, options.landmarks, camera.eyeEnu, frustum, advance,
                           table.groundM);
        deform->compute(landmarks.active(), *features, options.landmarks);
        deform->upload();
        blocks.setFrame(frameBlock(camera, aspect, options.style, bd));
        if (advance) {
            const bool atRest = options.loa.snapAtRest && appTimeS;
            snap = options.loa.snap ? 1.0f
                   : atRest ? snapAnimation.advance(camera.eyeEnu, camera.distanceM(), *appTimeS,
                                                    options.loa)
                            : 0.0f;
        }
        f.snap = snap;
        blocks.setLoa(loaBlock(m, options.loa, snap, ref));
        blocks.setBend(bendBlock(bd));
        blocks.setLandmarks(landmarks.block(options.landmarks));
        blocks.bind();
        featureState->update(programs.featureState, features->texture(), *lensFields);
        f.stats.activeLandmarks = std::uint32_t(landmarks.active().size());
        for (const loa::CityTile &t :
             loa::cityTilesInView(m, options.loa, ref, frustum, bd, f.lenses)) {
            if (cache->hasFailed(t.tile)) continue;
            ++f.stats.tilesNeeded;
            if (const GpuTile *g = cache->request(t.tile, frame))
                f.city.push_back(
                    {t.tile, m.tiles[t.tile].loa, m.tiles[t.tile].lastLoa, t.nearM, t.farM, g});
        }
        if (!terrainLod->empty()) {
            const TerrainLod::View view{
                camera.eyeEnu, camera.fovYDeg, height, options.terrain.pixelError, &frustum, &bd};
            const auto sel = terrainLod->select(
                view, [&](std::uint32_t t) { return cache->request(t, frame) != nullptr; },
                [&](std::uint32_t t) { return cache->hasFailed(t); });
            f.stats.tilesNeeded += sel.needed;
            for (std::uint32_t t : sel.tiles)
                f.terrain.push_back({t, cache->request(t, frame)});
        }
        f.stats.tilesResident = std::uint32_t(f.city.size() + f.terrain.size());
        f.stats.tilesFailed = cache->failedCount();
        f.stats.gpuBytes = cache->gpuBytes();
        f.stats.cpuBytes = cache->cpuBytes();
        f.stats.tilesEvicted = cache->evictedCount();
        f.stats.tilesDecoded = cache->decodedCount();
        f.stats.complete = f.stats.tilesResident == f.stats.tilesNeeded;
        return f;
    }

    // The bent views' sky above their horizon, behind everything: bird's-eye rays above the
    // far ground's slope (elevation -alpha) never meet it; pedestrian rays above the horizontal
    // see the sky wherever the bent-up city does not stand in front.
    void drawSky(const Bend &bd, int width, int height) {
        if (!bd.active()) return;
        const MapStyle &s = options.style;
        programs.sky.use();
        programs.sky.set("u_invViewProj",
                         glm::mat4(glm::inverse(camera.viewProjection(double(width) / height))));
        programs.sky.set("u_horizonSin", float(std::sin(std::min(0.0, bd.sigma * bd.angleRad))));
        programs.sky.set("u_skyHorizon", s.skyHorizon);
        programs.sky.set("u_skyZenith", s.skyZenith);
        programs.sky.set("u_clear", s.clearColor);
        gl::setPassState(gl::PassState::Background);
        gl::drawFullScreenTriangle(skyVao);
        gl::setPassState(gl::PassState::Opaque);
    }

    const gl::Texture *lensFields = nullptr; // this frame's, from prepare()
    CityInputs cityInputs(std::uint32_t kinds = ~0u) const {
        return {&features->texture(), &deform->texture(),      &options.style, kinds,
                lensFields,           &featureState->texture()};
    }

    // Stepped terrain: the draped kinds of the city tiles in view, from straight above, into
    // the drape texture (same LOA weights, no bend, no fog), for the terrain shader to paint.
    void renderDrape(Frame &f) {
        const pack::Manifest &m = pack->manifest();
        const auto &tb = m.terrain.boundsM;
        std::array<double, 4> region{tb[0], tb[1], tb[2], tb[3]};
        if (!f.city.empty()) {
            std::array<double, 4> u{1e300, 1e300, -1e300, -1e300};
            for (const CityDraw &c : f.city) {
                const auto &t = m.tiles[c.tile];
                u = {std::min(u[0], double(t.boundsM[0])), std::min(u[1], double(t.boundsM[1])),
                     std::max(u[2], double(t.boundsM[3])), std::max(u[3], double(t.boundsM[4]))};
            }
            region = {std::max(region[0], u[0]), std::max(region[1], u[1]),
                      std::min(region[2], u[2]), std::min(region[3], u[3])};
        }
        if (!(region[2] > region[0] && region[3] > region[1])) return;
        gl::FrameBlock fb = frameBlock(camera, 1.0, options.style, Bend{});
        const glm::mat4 vp(
            drapeViewProjection(region, m.terrain.minM - 50.0, m.terrain.maxM + 100.0));
        std::copy_n(&vp[0][0], 16, fb.viewProj);
        blocks.setFrame(fb);
        blocks.setBend(bendBlock(Bend{}));
        blocks.bind();
        FrameStats ignored;
        drape.render(region, [&] {
            drawCity(programs.city, f.city, m, options.loa, cityInputs(drapedKinds()),
                     {features.get(), reference(), f.snap, f.lenses,
                      f.lensWeights ? &*f.lensWeights : nullptr},
                     ignored);
        });
        blocks.setBend(bendBlock(f.bend)); // the caller restores the frame block
    }

    FrameStats renderColour(int width, int height) {
        Frame f = prepare(width, height, true);
        const bool draping = options.terrain.drape &&
                             options.terrain.mode == TerrainMode::Stepped && !f.terrain.empty() &&
                             !f.city.empty(); // terrain alone: nothing to drape
        if (draping) {
            renderDrape(f);
            blocks.setFrame(frameBlock(camera, double(width) / height, options.style, f.bend));
            blocks.bind();
        }
        gl::beginOpaqueFrame(width, height, options.style.clearColor);
        drawSky(f.bend, width, height);
        if (ground && options.style.ground) {
            const std::uint64_t n = ground->draw(
                programs.ground, options.style.kindColours[std::size_t(pack::FeatureKind::Ground)]);
            f.stats.drawCalls++;
            f.stats.triangles += n;
        }
        terrainPass.draw(programs.terrain, f.terrain, pack->manifest().terrain, options.terrain,
                         options.style, f.stats, draping ? &drape : nullptr);
        drawCity(programs.city, std::move(f.city), pack->manifest(), options.loa,
                 cityInputs(draping ? ~drapedKinds() : ~0u),
                 {features.get(), reference(), f.snap, f.lenses,
                  f.lensWeights ? &*f.lensWeights : nullptr},
                 f.stats);
        if (!route.pass().empty()) {
            f.stats.triangles += route.pass().draw(programs.route, camera, height, options.route);
            f.stats.drawCalls += 2;
        }
        labels->draw(programs.label, camera, f.bend, width, height, options.labels, appTimeS,
                     landmarks.active(), terrainPass.contourAnchors(),
                     f.stats); // last, in screen space
        LOAMAP_GL_CHECK("MapRenderer::render");
        return f.stats;
    }

    // Draws the id pass into the internal target, waiting for every needed tile.
    void renderIdPass(int width, int height) {
        for (int i = 0; i < 2000; ++i) {
            Frame f = prepare(width, height, false);
            const GLuint previous = idPass.begin(width, height);
            terrainPass.draw(programs.terrainIds, f.terrain, pack->manifest().terrain,
                             options.terrain, options.style, f.stats);
            drawCityIds(programs.cityIds, f.city, cityInputs(), f.stats);
            idPass.end(previous);
            if (f.stats.complete) break;
            std::this_thread::sleep_for(std::chrono::milliseconds(1)); // workers decode
        }
    }
};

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
    auto programs = MapPrograms::build();
    if (!programs) return tl::unexpected(programs.error());
    impl->programs = std::move(*programs);
    const pack::Manifest &m = impl->pack->manifest();
    impl->features = std::make_unique<FeatureTable>(m);
    for (const pack::Landmark &l : m.landmarks)
        impl->landmarkGround.push_back(
            l.featureId < impl->features->idCount() ? impl->features->ground(l.featureId) : 0.0f);
    impl->features->upload(m);
    impl->deform = std::make_unique<DeformationTexture>(impl->features->idCount());
    impl->terrainLod = std::make_unique<TerrainLod>(m);
    if (impl->terrainLod->empty()) impl->ground = std::make_unique<GroundPass>(m.origin.boundsM);
    impl->cache = std::make_unique<TileCache>(impl->pack, options.streaming.decodeThreads);
    // A lens decision reads a block's footprint disc: fields reach that far beyond a shape.
    double margin = 0.0;
    for (const pack::Feature &f : m.features)
        if (f.kind == pack::FeatureKind::Block)
            margin = std::max(margin, 0.5 * std::hypot(double(f.boundsM[2] - f.boundsM[0]),
                                                       double(f.boundsM[3] - f.boundsM[1])));
    impl->lenses = std::make_unique<LensStack>(m.loas.size(), margin);
    impl->featureState = std::make_unique<FeatureStatePass>(impl->features->idCount());
    impl->labels = std::make_unique<LabelLayer>(m);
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
    d.cache->setBudgets(o.streaming.gpuBudgetBytes, o.streaming.cpuBudgetBytes);
    d.refreshLandmarks();
    if (routeChanged) return d.route.refreshLenses(o.route, *d.lenses);
    return {};
}

Result<void> MapRenderer::setRoute(const std::vector<glm::dvec2> &pointsM) {
    Impl &d = *mImpl;
    const pack::Manifest &m = d.pack->manifest();
    if (const std::string why = routeProblem(pointsM, m.origin); !why.empty())
        return fail(ErrorCode::InvalidArgument, why);
    auto ok = d.route.set(pointsM, m.roads, d.options.route, *d.lenses);
    d.refreshLandmarks();
    d.labels->setRoute(d.route.points());
    return ok;
}

void MapRenderer::clearRoute() {
    mImpl->route.clear(*mImpl->lenses);
    mImpl->refreshLandmarks();
    mImpl->labels->setRoute({});
}

const std::vector<glm::dvec2> &MapRenderer::route() const noexcept { return mImpl->route.points(); }

Result<LensId> MapRenderer::addLens(const GeneralizationLens &lens) {
    return mImpl->lenses->add(lens);
}
Result<void> MapRenderer::updateLens(LensId id, const GeneralizationLens &lens) {
    return mImpl->lenses->update(id, lens);
}
bool MapRenderer::removeLens(LensId id) {
    mImpl->route.forgetLens(id);
    return mImpl->lenses->remove(id);
}
std::size_t MapRenderer::lensCount() const noexcept { return mImpl->lenses->size(); }
glm::dvec3 MapRenderer::loaReference() const { return mImpl->reference(); }

const MapOptions &MapRenderer::options() const noexcept { return mImpl->options; }
void MapRenderer::setCamera(const Camera &camera) { mImpl->camera = camera; }
const Camera &MapRenderer::camera() const noexcept { return mImpl->camera; }
void MapRenderer::update(const Camera &camera, double timeS) {
    mImpl->camera = camera;
    mImpl->appTimeS = timeS;
}
void MapRenderer::setTileErrorCallback(TileErrorCallback cb) {
    mImpl->cache->setErrorCallback(std::move(cb));
}
const pack::Manifest &MapRenderer::manifest() const noexcept { return mImpl->pack->manifest(); }
const std::vector<LandmarkState> &MapRenderer::activeLandmarks() const noexcept {
    return mImpl->landmarks.active();
}
Bend MapRenderer::currentBend() const { return mImpl->bend(); }
std::vector<DrawnLabel> MapRenderer::drawnLabels() const { return mImpl->labels->drawn(); }
std::array<float, 4> MapRenderer::loaRange(std::uint32_t loa) const {
    return loa::rangeOf(mImpl->pack->manifest(), mImpl->options.loa, loa);
}

FrameStats MapRenderer::render(int width, int height) { return mImpl->renderColour(width, height); }

FrameStats MapRenderer::renderComplete(int width, int height, int maxFrames) {
    FrameStats st;
    const GLuint fbo = gl::boundFramebuffer();
    for (int i = 0; i < maxFrames; ++i) {
        gl::bindFramebuffer(fbo);
        st = render(width, height);
        if (st.complete && !mImpl->cache->busy()) break;
        if (!st.complete) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return st;
}

std::uint32_t MapRenderer::pick(int x, int y, int width, int height) {
    if (x < 0 || y < 0 || x >= width || y >= height) return 0;
    mImpl->renderIdPass(width, height);
    return mImpl->idPass.idAt(x, y);
}

std::vector<std::uint8_t> MapRenderer::renderIds(int width, int height) {
    mImpl->renderIdPass(width, height);
    return mImpl->idPass.readAll();
}

} // namespace loamap

// SPDX-License-Identifier: MIT
// The renderer's state: one object per technique (docs/architecture.md) and the frame order
// that runs them. Private to render/: MapRenderer.cpp is the facade over it.
#pragma once

#include "gl/Draw.h"
#include "gl/GlCheck.h"
#include "labels/LabelLayer.h"
#include "landmarks/DeformationTexture.h"
#include "landmarks/LandmarkCages.h"
#include "landmarks/LandmarkFrame.h"
#include "landmarks/LandmarkTable.h"
#include "lens/LensStack.h"
#include "loa/CityPass.h"
#include "loa/FeatureStatePass.h"
#include "loa/LoaSelection.h"
#include "loa/SnapAnimation.h"
#include "nav/LocationTrack.h"
#include "nav/PuckPass.h"
#include "nav/RouteTrack.h"
#include "render/FrameUniforms.h"
#include "render/GroundPass.h"
#include "render/IdPass.h"
#include "render/MapPrograms.h"
#include "render/OptionsCheck.h"
#include "route/RoadLinesPass.h"
#include "route/RouteGeometry.h"
#include "route/RouteOverlay.h"
#include "scene/FeatureTable.h"
#include "scene/TileCache.h"
#include "shadow/ShadowMap.h"
#include "terrain/DrapeTexture.h"
#include "terrain/TerrainLod.h"
#include "terrain/TerrainPass.h"
#include "view/Culling.h"
#include "view/ViewAnimation.h"

#include <loamap/CameraController.h>
#include <loamap/MapRenderer.h>

#include <chrono>
#include <memory>
#include <thread>

namespace loamap {

struct MapRenderer::Impl {
    std::shared_ptr<const pack::PackReader> pack;
    MapOptions options;
    Camera camera;
    MapPrograms programs;
    gl::UniformBlocks blocks{gl::NoCreate}; // made by buildGl
    std::unique_ptr<TileCache> cache;
    std::unique_ptr<FeatureTable> features;
    std::unique_ptr<DeformationTexture> deform;
    std::unique_ptr<LandmarkCages> cages;
    std::unique_ptr<TerrainLod> terrainLod;
    LandmarkFrame landmarks;
    loa::SnapAnimation snapAnimation;
    float snap = 0.0f;                 // this frame's snap amount (picking repeats it)
    std::vector<float> landmarkGround; // ground height under each landmark (pack order)
    TerrainPass terrainPass;
    DrapeTexture drape;                 // stepped terrain: roads and areas from above
    std::unique_ptr<GroundPass> ground; // packs without terrain
    // Several packs: the land beyond them all, one ring about the box around their extents
    // (joinedBeyond() makes it after the packs change), and whether their boxes fill that box.
    std::unique_ptr<GroundPass> joinedGround;
    bool joinedCovered = false;
    ViewAnimation viewAnimation;
    IdPass idPass;
    std::unique_ptr<LensStack> lenses;
    std::unique_ptr<FeatureStatePass> featureState;
    std::unique_ptr<LabelLayer> labels;
    RouteOverlay route;
    RoadLinesPass roadLines;       // the roads' minimum width on screen
    std::vector<float> lineCoverM; // by feature: RoadLinesPass::coveredWidths
    RouteTrack routeTrack;         // the fixes matched to the route, its maneuvers
    LocationTrack locationTrack;   // the shown position between fixes
    // Another pack's renderer (a layer): the first pack's user position, carried into this
    // pack's frame each frame (carryCamera); the track above stays empty.
    std::optional<ShownLocation> carriedLocation;
    ShownLocation here() const {
        return carriedLocation ? *carriedLocation : locationTrack.at(now());
    }
    PuckPass puck;
    std::vector<Marker> markers;                   // the app's, by id
    std::vector<MarkerCandidate> markerCandidates; // this frame's, on the ground drawn
    // What the candidates' ground was found on: the terrain tiles of that frame and the
    // markers' version (setMarker, removeMarker); the same again reuses them.
    std::vector<std::uint32_t> markerGroundTiles;
    std::uint64_t markersVersion = 0, markerGroundVersion = ~0ull;
    ShownLocation shownLocation; // this frame's (MapRenderer::render), on the ground at:
    double shownGroundZ = 0.0;
    LandmarkTable table;                  // what the frame selects landmarks from (task-adaptive)
    gl::VertexArray skyVao{gl::NoCreate}; // no attributes: the sky from gl_VertexID
    std::uint64_t frame = 0;
    // The clock: update()'s time once an app drives it, else a monotonic clock.
    std::optional<double> appTimeS;
    std::chrono::steady_clock::time_point created = std::chrono::steady_clock::now();
    // Render on demand: something changed since the last frame, or that frame was
    // not yet at rest (tiles loading, an animation or fade running).
    bool dirty = true;
    bool lastSettled = false;
    std::uint64_t inputsVersion = 0; // bumped by every change but the camera's (the drape cache)
    // What a cached pass (the drape texture, the sun's map) was last drawn from: a frame with
    // the same draws draws it no more.
    struct PassKey {
        std::array<double, 4> region{};
        glm::dvec3 eye{0.0}, target{0.0}, reference{0.0};
        glm::dvec2 location{0.0};
        float snap = 0.0f;
        std::uint64_t version = 0;
        int size = 0;
        std::vector<std::uint32_t> tiles;
        std::vector<float> landmarks; // id, scale, offset of each enhanced landmark
        bool operator==(const PassKey &) const = default;
    };
    std::optional<PassKey> drapeKey, shadowKey;
    std::unique_ptr<ShadowMap> shadowMap; // the sun's depth map (style.depth_cues)
    std::optional<SunView> sun;           // this frame's, when the map holds its shadows
    float cityTopM = 0.0f;                // the highest roof of the pack
    std::uint64_t shadowRenders = 0;
    std::uint64_t drapeRenders = 0;
    std::vector<LandmarkState> lastActive;
    std::unique_ptr<ViewProbe> probe;       // made on first use (render/RendererProbe)
    std::vector<std::uint32_t> lastTerrain; // terrain tiles of the last frame (groundHeight)
    mutable std::unique_ptr<NetworkGround> networkGround; // without terrain: the nodes' heights

    // The app's GL context is gone (MapRenderer::contextLost) until it says it is back: no GL
    // is called, render and pick draw nothing.
    bool contextLost = false;
    // The GL objects that follow from the pack and the app's content alone: programs, uniform
    // blocks, feature tables, ground, road lines, the markers' atlas. create() makes them, and
    // contextRestored again (render/MapContext.cpp). Everything else is made when first drawn.
    Result<void> buildGl();
    // Forgets every GL object without calling GL (the context that owned them is gone); the
    // CPU state (camera, route, lenses, content, label fades, landmark motion) stays.
    void forgetGl();
    // Drops cached tiles down to `keep` (0..1) of the bytes held now; at 0 also the stepped
    // meshes, the drape and the sun's map. The next frames refill what they need.
    void trimMemory(double keep);

    double now() const {
        if (appTimeS) return *appTimeS;
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - created).count();
    }
    // Another pack's renderer (a layer): the first pack's bend carried into this pack's frame
    // each frame (carryCamera): one bend for the frame, not one per pack's extent.
    std::optional<Bend> carriedBend;
    // A layer: every pack's landmarks as the first pack chose them, in this frame (its own
    // untagged, the others' ids above 24 bits: their zones clip and squeeze its blocks and
    // buildings too, and no id of its features matches them).
    std::optional<std::vector<LandmarkState>> carriedLandmarks;
    // This pack's own of landmarks.active() (its features' ids).
    std::vector<LandmarkState> ownLandmarks;
    // Selects, scales and displaces the landmarks, every pack's at once (render/MapPacks.cpp).
    void evaluateLandmarks(const Frustum &frustum, bool advance);
    Bend bend() const {
        if (carriedBend) return *carriedBend;
        return viewAnimation.bendAt(
            targetBend(camera, options.view,
                       layers.empty() ? pack->manifest().origin.boundsM : unionBounds()),
            now(), options.view.transitionSeconds);
    }

    // The position as drawn: outside the pack's bounds, at their edge, the arrow pointing the way
    // to it (the map has nothing to show out there).
    ShownLocation drawnLocation() const {
        ShownLocation s = locationTrack.at(now());
        if (!s.valid) return s;
        const auto b = layers.empty() ? pack->manifest().origin.boundsM : unionBounds();
        const glm::dvec2 c(std::clamp(s.positionM.x, b[0], b[2]),
                           std::clamp(s.positionM.y, b[1], b[3]));
        if (c == s.positionM) return s;
        const glm::dvec2 d = s.positionM - c;
        s.headingDeg = std::fmod(glm::degrees(std::atan2(d.x, d.y)) + 360.0, 360.0);
        s.positionM = c, s.accuracyM = 0.0;
        return s;
    }

    glm::dvec3 reference() const {
        if (options.loa.reference == LodReference::Eye) return camera.eyeEnu;
        if (options.loa.focusEnu) return *options.loa.focusEnu;
        // The user's position where there is one: detail follows the user.
        if (const ShownLocation s = here(); s.valid)
            return glm::dvec3(s.positionM, camera.targetEnu.z);
        return camera.targetEnu;
    }

    std::function<void(std::vector<LandmarkState> &)> confineLandmarks() const {
        std::vector<loa::Range> r; // the cages of the LOA dominant where a landmark stands
        for (std::uint32_t k = 0; k < pack->manifest().loas.size() && options.landmarks.cages; ++k)
            r.push_back(loa::rangeOf(pack->manifest(), options.loa, k));
        if (r.empty()) return {};
        return cages->confiner(camera.eyeEnu, camera.targetEnu.z,
                               [r](float d) { return loa::dominantLoa(r, d); });
    }

    void refreshLandmarks() {
        table = taskLandmarks(pack->manifest().landmarks, landmarkGround, options.landmarks,
                              route.turns());
    }

    struct Frame {
        float snap = 0.0f;                      // 0 cross-fade .. 1 only the dominant LOA
        Bend bend;                              // the bend every pass of this frame uses
        std::vector<LensRegion> lenses;         // where lenses change what is drawn
        std::optional<LensWeights> lensWeights; // per-feature cuts: the CPU twin
        std::vector<CityDraw> city;
        std::vector<std::vector<FeatureRun>> cityRuns; // what city's runs point into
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
        const ShownLocation at = here();
        lenses->setLocation(at.valid ? std::optional<glm::dvec2>(at.positionM) : std::nullopt,
                            at.headingDeg);
        lenses->followView(lookAt);
        f.lenses = lenses->regions(lookAt);
        if (options.loa.lensCut == LensCut::Feature && lenses->size() > 0)
            f.lensWeights.emplace(lenses->placed(lookAt), *features);
        lensFields = &lenses->fields();
        blocks.setLenses(lenses->block(lookAt, options.loa.lensCut == LensCut::Fragment));
        evaluateLandmarks(frustum, advance);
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
        featureState->update(programs.featureStateFor(bd.active(), lenses->size() > 0),
                             features->texture(), *lensFields);
        f.stats.activeLandmarks = std::uint32_t(ownLandmarks.size());
        gatherCity(f, frustum, height, advance);
        if (!terrainLod->empty()) {
            const TerrainLod::View view{
                camera.eyeEnu, camera.fovYDeg, height, options.terrain.pixelError, &frustum, &bd};
            const auto sel = terrainLod->select(
                view, [&](std::uint32_t t) { return cache->request(t, frame) != nullptr; },
                [&](std::uint32_t t) { return cache->hasFailed(t); });
            f.stats.tilesNeeded += sel.needed;
            for (std::uint32_t t : sel.tiles)
                f.terrain.push_back({t, cache->request(t, frame)});
            if (advance) {
                lastTerrain.clear();
                for (const TerrainPass::Tile &t : f.terrain)
                    lastTerrain.push_back(t.index);
            }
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
        CityInputs in;
        in.features = &features->texture(), in.deform = &deform->texture();
        in.style = &options.style, in.kindMask = kinds;
        in.lensFields = lensFields, in.featureState = &featureState->texture();
        const auto &a = landmarks.active(); // only enlarged ones clip (landmarkClips)
        const auto big = [](const LandmarkState &l) { return l.scale > 1.0001f; };
        if (options.landmarks.enabled && options.landmarks.clipBlocks &&
            std::any_of(a.begin(), a.end(), big))
            for (std::uint32_t id : deform->touched())
                if (deform->texel(id)[3] > 0.5f) in.floorBlocks.push_back(id); // clip candidate
        std::sort(in.floorBlocks.begin(), in.floorBlocks.end());
        return in;
    }

    // Stepped terrain: the draped kinds of the city tiles in view, from straight above, into
    // the drape texture (same LOA weights, no bend, no fog), for the terrain shader to paint
    // (render/MapDrape.cpp).
    void renderDrape(Frame &f, int width, int height);
    // Depth cues: the sun's depth map of this frame's casters, when the style asks for shadows
    // (render/MapShadows.cpp); sets `sun`, or resets it.
    void renderShadows(Frame &f, int width, int height);
    // The frame block of the view, with the sun's map when there is one, bound; the map (or
    // the lit 1x1) on its unit.
    void bindViewFrame(const Frame &f, int width, int height);
    // The key of a cached pass drawn from this frame's draws over `region` at `size` texels.
    PassKey passKey(const Frame &f, const std::array<double, 4> &region, int size) const;

    // One frame of this pack alone: its scene, then its overlay (render/MapFrame.cpp).
    FrameStats renderColour(int width, int height);
    // The frame's 3D part: the passes it needs first (drape, sun's map), then sky, ground,
    // terrain, city and roads. `first`: this pack begins the frame (clears it, draws the sky);
    // `beyond`: the land beyond the pack's extent too (not when other packs share the frame).
    Frame renderScene(int width, int height, bool first, bool beyond);
    // The passes before the frame's (drape, sun's map), the view's blocks bound; the frame
    // begun (`first`: cleared, the sky drawn) or continued.
    Frame beginScene(int width, int height, bool first);
    // The city tiles in view into f.city, each with the version it draws (render/MapFrame.cpp);
    // `colour`: for a colour frame (road surfaces the lines cover left out), not the id pass.
    void gatherCity(Frame &f, const Frustum &frustum, int height, bool colour);
    // The flat ground of a pack without terrain (painted first: no depth).
    void drawGround(Frame &f, GroundPass::Part part, const GroundPass *pass = nullptr);
    // The land beyond every pack's extent (nullptr where the first pack has terrain).
    const GroundPass *joinedBeyond();
    // Terrain, city and the roads at their minimum width.
    void drawSceneBody(Frame &f, int width, int height);
    // This frame's label candidates, seen through its bend; what the placement puts first
    // (the markers, the corner with every pack's notices).
    void gatherLabels(const Frame &f, int width, int height);
    LabelExtras labelExtras() const;
    // What is drawn over the scene (every pack's scene, when several share the frame): the
    // route, the user's position, and the labels and markers placed.
    void renderOverlay(Frame &f, int width, int height);
    bool draping = false; // this frame's: stepped terrain painted from the drape texture

    // Other packs shown with this one (render/MapPacks.cpp): each drawn by a renderer of its
    // own from this camera carried into its local frame.
    struct Layer {
        std::uint32_t id = 0;
        std::uint32_t slot = 0; // 1..255, unique among the layers: its landmarks' tag
        std::unique_ptr<MapRenderer> map;
    };
    std::vector<Layer> layers;
    std::uint32_t nextLayerId = 1;
    // This pack's local metres to a layer's (through the geodetic position: exact, whatever
    // the distance between their origins).
    glm::dvec3 toLayer(const pack::Manifest &layer, glm::dvec3 p) const;
    FrameStats renderLayers(int width, int height);
    bool layersSettled = true;    // every other pack's last frame was settled
    std::uint32_t pickedPack = 0; // whose feature the last pick found (its place in packs())
    void forEachLayer(const std::function<void(MapRenderer &)> &f);
    // The options of a layer of pack `m`: the frame's corner is the first pack's (it lists
    // every pack's notices), a focus point carried into the layer's frame.
    MapOptions layerOptions(MapOptions o, const pack::Manifest &m) const {
        o.labels.attribution = false;
        if (o.loa.focusEnu) o.loa.focusEnu = toLayer(m, *o.loa.focusEnu);
        return o;
    }

    // Whether the frame just drawn is the last one needed while nothing changes: every tile
    // drawn, no view switch, snap, label fade or landmark displacement still moving.
    bool settled(const FrameStats &st) {
        const std::vector<LandmarkState> &shown = landmarks.active();
        bool still = shown.size() == lastActive.size();
        for (std::size_t i = 0; still && i < shown.size(); ++i)
            still = shown[i].featureId == lastActive[i].featureId &&
                    std::abs(shown[i].scale - lastActive[i].scale) < 1e-4f &&
                    glm::distance(shown[i].offsetM, lastActive[i].offsetM) < 1e-3f;
        lastActive = shown;
        const bool snapped =
            !appTimeS || !options.loa.snapAtRest || options.loa.snap || snapAnimation.settled();
        return still && snapped && st.complete && !cache->busy() && labels->settled() &&
               !viewAnimation.running(now(), options.view.transitionSeconds);
    }

    // Draws the id pass into the internal target, waiting for every needed tile; with other
    // packs, theirs into the same target (render/MapPacks.cpp), each marked by its place.
    void renderIdPass(int width, int height) {
        for (int i = 0; i < 2000; ++i) {
            Frame f = prepare(width, height, false);
            const GLuint previous = idPass.begin(width, height);
            drawIds(f, 0);
            const bool complete = drawLayerIds(width, height) && f.stats.complete;
            idPass.end(previous);
            if (complete) break;
            std::this_thread::sleep_for(std::chrono::milliseconds(1)); // workers decode
        }
    }
    // This pack's ids into the bound id target, as the frame's pack `place`.
    void drawIds(Frame &f, int place) {
        for (const gl::Program *p : {&programs.terrainIds, &programs.cityIds}) {
            p->use();
            p->set("u_idPack", place);
        }
        terrainPass.draw(programs.terrainIds, f.terrain, pack->manifest().terrain, options.terrain,
                         options.style, f.stats);
        drawCityIds(programs.cityIds, f.city, cityInputs(), f.stats);
    }
    // The other packs' ids over this one's, from the camera carried into each; whether every
    // tile they need was drawn.
    bool drawLayerIds(int width, int height);
    // The camera carried into a layer's frame.
    void carryCamera(Impl &layer) const;
    // A layer's local metres to this pack's.
    glm::dvec3 fromLayer(const pack::Manifest &layer, glm::dvec3 p) const;
    // Every pack's road network joined in this pack's frame (the first pack's alone without
    // layers), made on first use after the packs change.
    const pack::RoadNetwork &network() const;
    mutable std::unique_ptr<pack::RoadNetwork> joined;
    // The landmarks' cages over network() and the route, after the packs change.
    void refreshCages() {
        cages = std::make_unique<LandmarkCages>(network());
        cages->setRoute(route.points());
    }
    // A layer's box (x0, y0, x1, y1) in this pack's frame: the box around its corners.
    std::array<double, 4> boundsFromLayer(const pack::Manifest &layer,
                                          const std::array<double, 4> &b) const;
    // Every pack's notices, each once (attribution(), the corner): made when the packs change.
    std::vector<pack::Notice> notices;
    void refreshNotices();
    // The route's points, carried into each layer's label placer.
    void carryRoute();
    // The terrain tiles of the last frame, every pack's (groundHeight follows them).
    std::vector<std::uint32_t> groundTiles() const;
    // The box (this pack's metres) holding every pack's extent.
    std::array<double, 4> unionBounds() const;
};

} // namespace loamap

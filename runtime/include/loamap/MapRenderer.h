// SPDX-License-Identifier: MIT
#pragma once

#include <loamap/Camera.h>
#include <loamap/CameraController.h>
#include <loamap/Choremes.h>
#include <loamap/Landmarks.h>
#include <loamap/Lenses.h>
#include <loamap/MapContent.h>
#include <loamap/MapOptions.h>
#include <loamap/Navigation.h>
#include <loamap/NonLinearView.h>
#include <loamap/Result.h>
#include <loamap/Route.h>
#include <loamap/pack/PackReader.h>

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace loamap {

namespace testing {
class RendererInspector;
}

struct FrameStats {
    std::uint32_t drawCalls = 0;
    std::uint64_t triangles = 0;
    std::uint32_t tilesNeeded = 0;   ///< in view and in an active LOA range
    std::uint32_t tilesResident = 0; ///< of those, on the GPU and drawn
    std::uint32_t tilesFailed = 0;   ///< tiles that failed validation (ever)
    std::size_t gpuBytes = 0;
    std::size_t cpuBytes = 0;
    bool complete = false;             ///< every needed tile was drawn
    std::uint32_t activeLandmarks = 0; ///< enhanced landmarks (s > 1) in the uniform block
    std::uint32_t terrainTiles = 0;    ///< terrain tiles drawn
    std::uint64_t terrainTriangles = 0;
    double tessellationMs = 0.0;       ///< CPU step tessellation done this frame
    std::uint64_t tilesEvicted = 0;    ///< since creation: tiles dropped to stay in the GPU budget
    std::uint64_t tilesDecoded = 0;    ///< since creation: decodes finished (re-decodes count)
    std::uint32_t labelsDrawn = 0;     ///< labels drawn (fading ones included)
    std::uint32_t labelCandidates = 0; ///< labels with a position on screen
    double labelPlacementMs = 0.0;     ///< CPU time of this frame's label placement
    /** Nothing left to animate or load: while the camera and options stay as they are, the
     *  next frame would look the same (needsFrame() is false). */
    bool settled = false;
};

/**
 * Renders a pack multi-scale into the framebuffer that is bound when render() is called.
 * The application owns the GL ES 3 context and the framebuffer.
 *
 * A thin facade over one room per technique (docs/architecture.md): LOA selection and the city
 * pass (loa/), landmark frame and deformation texture (landmarks/), terrain LOD, stepped tiles,
 * lens and pass (terrain/), culling and the view animation (view/), the id pass (render/).
 * Tests and tools read more of it through loamap::testing::RendererInspector (loamap_testing).
 *
 * Frame loop: update(camera, timeS) sets the camera and the clock that animations read; each
 * render() advances the per-frame state (landmark selection and displacement) once and draws.
 * An app that never calls update() gets a monotonic clock read at render().
 *
 * Tiles are decoded (Draco) on worker threads and uploaded on the render thread, cached in
 * GPU memory within `gpuBudgetBytes` (least recently used evicted), culled per tile by the
 * view frustum and the LOA ranges. A tile that fails validation is reported through the
 * callback and skipped; the rest keeps rendering.
 *
 * Thread rules: every method must be called on the thread whose GL context is current (the
 * render thread); one renderer is never used from two threads at once. The decode workers are
 * the renderer's own and touch no GL. Between contextLost() and contextRestored() no method calls
 * GL, so they may run while no context is current.
 */
class MapRenderer {
  public:
    using TileErrorCallback = std::function<void(std::uint32_t tileIndex, const Error &error)>;

    static Result<std::unique_ptr<MapRenderer>> create(std::shared_ptr<const pack::PackReader> pack,
                                                       const MapOptions &options = {});
    ~MapRenderer();
    MapRenderer(const MapRenderer &) = delete;
    MapRenderer &operator=(const MapRenderer &) = delete;

    /** Fails (InvalidArgument) on range overrides of the wrong count or order. */
    Result<void> setOptions(const MapOptions &options);
    const MapOptions &options() const noexcept;
    void setCamera(const Camera &camera);
    const Camera &camera() const noexcept;
    /** Sets the camera and the animation clock (seconds on any monotonic clock, never going
     *  back). From the first call on, animations follow this clock only. */
    void update(const Camera &camera, double timeS);
    void setTileErrorCallback(TileErrorCallback callback);

    /** Requests what the view needs, uploads what has been decoded, and draws one frame into
     *  the bound framebuffer's `width` x `height` viewport. */
    FrameStats render(int width, int height);

    /** The app's GL context is gone (Android's onPause with the surface destroyed, WebGL's
     *  webglcontextlost): forgets every GL object without calling GL. The rest stays: camera,
     *  options, route, lenses, content, navigation, label fades. Until contextRestored(),
     *  render() draws nothing (not complete), pick() and queryRect() find nothing. */
    void contextLost();
    /** A new context is current: makes the GL objects again (programs, tables; tiles decode
     *  again as frames ask for them). The next complete frame is the one the lost context
     *  would have drawn. Fails (Shader) like create(); then the renderer stays lost. */
    Result<void> contextRestored();
    bool isContextLost() const noexcept;
    /** Memory pressure (Android's onTrimMemory): keeps at most `keep` (0..1) of the bytes the
     *  tile caches (GPU and decoded CPU) hold now, least recently used dropped first; also
     *  drops the stepped-terrain meshes, and at 0 the drape and the sun's map. Frames stay
     *  correct and refill what they need. Render thread (it frees GL objects). */
    void trimMemory(double keep);

    /** Shows `pack` with this renderer's in the same frame (a neighbouring region, say): its
     *  own renderer drawn from this camera carried into its local frame, sharing the depth
     *  buffer; this renderer's pack stays the frame of reference (camera, route, lenses,
     *  markers, picks). Returns an id for removePack. The options set later apply to every
     *  pack. */
    Result<std::uint32_t> addPack(std::shared_ptr<const pack::PackReader> pack);
    /** False for an id addPack did not give (or given and removed). */
    bool removePack(std::uint32_t id);
    /** Shows `pack` in place of the one added as `id` (a newer pack of the same region), from
     *  the next frame on: no frame shows a mix of the two. The id stays. */
    Result<void> replacePack(std::uint32_t id, std::shared_ptr<const pack::PackReader> pack);
    /** The road network routes run on: the first pack's, joined with every added pack's in its
     *  frame (their nodes carried into it, those within 1 m of a node there merged: the packs
     *  share the segments across a --bbox cut). shortestRoute on it crosses from pack to pack;
     *  setRoute draws and tracks a route on it. */
    const pack::RoadNetwork &roadNetwork() const;
    /** The packs shown: this renderer's first, then those added, in order. */
    std::size_t packCount() const noexcept;
    std::vector<std::shared_ptr<const pack::PackReader>> packs() const;

    /** Render on demand: true when the camera, the options, the route or a lens changed since
     *  the last render(), or that frame was not settled (tiles loading, a view switch, snap,
     *  label fade or landmark displacement in progress). An idle map needs no frames. */
    bool needsFrame() const noexcept;

    /** The scene as CameraController gestures see it: points drawn through the view mode's
     *  bend, the surface under a pixel from the id pass (a building's box, else the ground of
     *  the road network's node heights). Lives as long as the renderer. */
    ViewProbe &viewProbe();

    /** The height of the ground drawn at `pointM` (local metres): the terrain tiles of the last
     *  frame (their triangles), else the road network's node heights, else 0. */
    double groundHeight(glm::dvec2 pointM) const;

    /** Feature id under pixel (x right, y down from the top), 0 = nothing; kPickLocation where
     *  the user's position is drawn (within half its size of its point). Renders the id pass
     *  for the current camera into an internal framebuffer. Changes no animation state: the
     *  landmarks keep the selection and displacement of the last rendered frame. With several
     *  packs, the id is of the pack drawn there (hit() says which). */
    std::uint32_t pick(int x, int y, int width, int height);

    /** What is under pixel (x, y): a marker, a POI, the user's position (as drawn in the last
     *  frame), else pick()'s feature. */
    Hit hit(int x, int y, int width, int height);
    /** The features of pack `pack` (its place in packs()) drawn in the window rectangle
     *  [x0, x1) x [y0, y1) (pixels, y down), from the id pass for the current camera, in
     *  ascending id order. */
    std::vector<std::uint32_t> queryRect(int x0, int y0, int x1, int y1, int width, int height,
                                         std::uint32_t pack = 0);
    /** The record of feature `id` of pack `pack` (its place in packs(), as Hit::pack gives it);
     *  nothing for an unknown id or pack. */
    std::optional<FeatureInfo> featureInfo(std::uint32_t id, std::uint32_t pack = 0) const;
    /** POI `index` of pack `pack` (loamap-inspect --pois; Hit::pack); nothing when out of
     *  range. Another pack's point is given in the first pack's frame. */
    std::optional<PoiInfo> poiInfo(std::uint32_t index, std::uint32_t pack = 0) const;
    /** The notices the packs' sources ask to be shown, every pack's once (drawn in the corner
     *  unless LabelOptions::attribution is off). */
    const std::vector<pack::Notice> &attribution() const noexcept;

    /** Adds or replaces (same id) a marker. InvalidArgument names the problem: an id above
     *  kMaxMarkerId, an image of the wrong size or over kMaxMarkerSidePx, an anchor outside
     *  0..1, a position not finite or farther than 1 km outside the pack, too many markers. */
    Result<void> setMarker(const Marker &marker);
    /** False when there is no such marker. */
    bool removeMarker(std::uint32_t id);
    const std::vector<Marker> &markers() const noexcept;

    const pack::Manifest &manifest() const noexcept;

    /** Draws `pointsM` (local metres, the pack's frame) as the route overlay, on the ground
     *  the road network gives, and (RouteOverlayOptions::corridor) adds its corridor lens
     *  (the line buffered to corridorHalfWidthM, LOA corridorLoa, above other lenses) and a
     *  destination lens (a circle at the last point). Replaces any route. InvalidArgument
     *  for fewer than 2 points, a point that is not finite or one farther than 1 km outside
     *  the pack. */
    Result<void> setRoute(const std::vector<glm::dvec2> &pointsM);
    void clearRoute();
    /** The route set, as given (empty: none). */
    const std::vector<glm::dvec2> &route() const noexcept;
    /** The route as a wayfinding choreme (choremeRoute of the route and its maneuvers; drawn
     *  far from the city with RouteOverlayOptions::choremes). */
    const ChoremeRoute &choreme() const noexcept;
    /** The route's maneuvers (routeManeuvers on the pack's road network; empty: no route). */
    const std::vector<Maneuver> &maneuvers() const noexcept;

    /** The user's position (Navigation.h): a fix as from a phone's GPS, about once a second.
     *  Between fixes the shown position moves on by speed and heading, eased towards each new
     *  fix; a fix outside the pack's bounds is accepted (drawn at their edge, the arrow pointing
     *  the way to it). Each fix is also matched to the route
     *  (routeProgress). InvalidArgument for a latitude or longitude out of range. */
    Result<void> setLocation(const Location &fix);
    /** The same at `positionM` (local metres; the fix's latitude and longitude are not read). */
    Result<void> setLocationEnu(glm::dvec2 positionM, const Location &fix);
    void clearLocation();
    /** Where the user is shown now (the clock of update()). */
    ShownLocation location() const;
    /** The progress along the route set, from the fixes since it was set. */
    RouteProgress routeProgress() const;

    /** Generalization lenses (Lenses.h): at most kMaxLenses, the route's included. Moving
     *  a lens (offsetM, anchor) or changing its LOA, priority or edge is cheap; a new shape
     *  re-rasterizes its distance field once. InvalidArgument names the problem. */
    Result<LensId> addLens(const GeneralizationLens &lens);
    Result<void> updateLens(LensId id, const GeneralizationLens &lens);
    /** False when there is no such lens. */
    bool removeLens(LensId id);
    std::size_t lensCount() const noexcept;

  private:
    friend class testing::RendererInspector; // what tests and tools read (loamap_testing)
    struct Impl;
    explicit MapRenderer(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> mImpl;
};

} // namespace loamap

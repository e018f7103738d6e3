// SPDX-License-Identifier: MIT
#pragma once

#include <loamap/Camera.h>
#include <loamap/CameraController.h>
#include <loamap/Landmarks.h>
#include <loamap/Lenses.h>
#include <loamap/MapOptions.h>
#include <loamap/NonLinearView.h>
#include <loamap/Result.h>
#include <loamap/pack/PackReader.h>

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace loamap {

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

/** A label drawn in the last frame (issue 14): window pixels, y down. */
struct DrawnLabel {
    std::uint32_t label = 0; ///< index in the manifest's labels
    std::string text;
    pack::LabelKind kind = pack::LabelKind::Road;
    std::array<float, 4> bboxPx{};
    std::vector<std::array<float, 4>> glyphsPx; ///< one box per drawn glyph
    /** Each glyph's baseline angle from +x in degrees (y down; upright: within ±90). */
    std::vector<float> glyphAnglesDeg;
    float opacity = 1.0f;
};

/**
 * Renders a pack multi-scale into the framebuffer that is bound when render() is called.
 * The application owns the GL ES 3 context and the framebuffer.
 *
 * A thin facade over one room per technique (docs/architecture.md): LOA selection and the city
 * pass (loa/), landmark frame and deformation texture (landmarks/), terrain LOD, stepped tiles,
 * lens and pass (terrain/), culling, view animation and the id pass (render/).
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
 * Thread rules: every method must be called on the thread whose GL context is current.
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

    /** Renders frames until every needed tile is drawn (headless snapshots), at most
     *  `maxFrames`; returns the last frame's stats. */
    FrameStats renderComplete(int width, int height, int maxFrames = 2000);

    /** Feature id under pixel (x right, y down from the top), 0 = nothing. Renders the id pass
     *  for the current camera into an internal framebuffer. Changes no animation state: the
     *  landmarks keep the selection and displacement of the last rendered frame. */
    std::uint32_t pick(int x, int y, int width, int height);

    /** The whole id buffer, RGBA8 rows top-down, RGB = 24-bit id (R high byte). Draws the
     *  id pass with every needed tile (like renderComplete). */
    std::vector<std::uint8_t> renderIds(int width, int height);

    /** The range in use for LOA `loa` (override or pack). */
    std::array<float, 4> loaRange(std::uint32_t loa) const;
    /** contribution(d) for a range: the CPU twin of loaContribution() in the shader. */
    static float contribution(const std::array<float, 4> &range, float distanceM);

    const pack::Manifest &manifest() const noexcept;

    /** The landmarks enhanced in the last frame (scale, displacement), most important first. */
    const std::vector<LandmarkState> &activeLandmarks() const noexcept;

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

    /** Generalization lenses (Lenses.h): at most kMaxLenses, the route's included. Moving
     *  a lens (offsetM, anchor) or changing its LOA, priority or edge is cheap; a new shape
     *  re-rasterizes its distance field once. InvalidArgument names the problem. */
    Result<LensId> addLens(const GeneralizationLens &lens);
    Result<void> updateLens(LensId id, const GeneralizationLens &lens);
    /** False when there is no such lens. */
    bool removeLens(LensId id);
    std::size_t lensCount() const noexcept;

    /** Where LOA distances are measured from this frame: the eye, or (LodReference::Focus)
     *  the focus point or look-at. */
    glm::dvec3 loaReference() const;

    /** The labels drawn in the last rendered frame. */
    std::vector<DrawnLabel> drawnLabels() const;

    /** The bend in effect for the current camera (mid-animation when switching modes); the
     *  same one the shaders use. bendPoint(currentBend(), p) is where p is drawn. */
    Bend currentBend() const;

  private:
    struct Impl;
    explicit MapRenderer(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> mImpl;
};

} // namespace loamap

// SPDX-License-Identifier: MIT
#pragma once

#include <loamap/Camera.h>
#include <loamap/Landmarks.h>
#include <loamap/NonLinearView.h>
#include <loamap/Result.h>
#include <loamap/pack/PackReader.h>

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

namespace loamap {

enum class TerrainMode { Smooth, Stepped };
enum class TerrainStyle { Shaded, Hypsometric, Tinted, Tanaka };
/** Where γ (smooth 0 .. stepped 1) comes from. */
enum class GammaMode { Global, Distance, Lens };

/** How LOAs hand over inside their overlap (thesis 3.9.3). */
enum class TransitionMode {
    Alpha,    ///< transparency blending, alpha = contribution
    Vertical, ///< appearing items grow from the ground, disappearing ones shrink to their parent
};

struct MapOptions {
    TransitionMode transition = TransitionMode::Alpha;
    /** Show only the dominant LOA (no blending); apps set it when the camera stops. */
    bool snap = false;
    /** Shade buildings and blocks by height (light low, dark 80 m and up) instead of flat. */
    bool colourByHeight = false;
    /** Per-LOA validity ranges (d_start, d_fullStart, d_fullEnd, d_end) replacing the pack's;
     *  empty keeps the pack's. Must hold one range per LOA when set. */
    std::vector<std::array<float, 4>> loaRangeOverrides;
    std::size_t gpuBudgetBytes = 256u << 20; ///< vertex + index buffers of resident tiles
    std::size_t cpuBudgetBytes = 128u << 20; ///< decoded tiles waiting for upload
    int decodeThreads = 1;                    ///< worker threads decoding Draco tiles

    // Landmark enhancement (thesis ch. 4).
    bool landmarks = true;
    int maxLandmarks = 16; ///< MaxLM: the most important landmarks in view (1..64)
    /** Replaces every landmark's d_start (metres); unset keeps the pack's. */
    std::optional<float> dStartOverrideM;
    /** Blend half-width eps as a fraction of (d_end - d_start) (thesis: 0.1). */
    float epsilonFraction = 0.1f;
    float zeta = 2.0f;        ///< distortion zone radius zeta * s * r
    bool clipBlocks = true;   ///< clip generalized blocks inside zones (else squeeze them)
    float breathing = 0.0f;   ///< > 0: landmarks still grow a little when approached
    float maxScale = 4.0f;    ///< cap on s, so a landmark far out never dwarfs the city
    /** Largest change of a landmark's offset per frame, as a fraction of its s * r. */
    float maxOffsetStep = 0.1f;

    // Non-linear views (thesis 4.5.3).
    ViewMode view = ViewMode::Perspective;
    std::optional<double> focusDistanceM; ///< s0; unset: ground distance to the look-at point
    std::optional<double> bendRadiusM;    ///< R; unset: half the camera distance
    std::optional<double> bendAngleDeg;   ///< α; unset: 60, faded by pitch
    /** Seconds a change of `view` takes to animate (0: immediate). */
    double viewTransitionSeconds = 0.4;

    // Terrain (thesis ch. 5).
    TerrainMode terrain = TerrainMode::Smooth;
    int terrainLevels = 10;             ///< isovalues: N levels over the terrain's range ...
    std::optional<double> terrainStepM; ///< ... or every step metres (wins when set)
    std::optional<double> isoBaseM;     ///< base height (default: the terrain minimum)
    int indexEvery = 5;                 ///< every k-th isoline is an index contour (0: none)
    TerrainStyle terrainStyle = TerrainStyle::Hypsometric;
    GammaMode gammaMode = GammaMode::Global;
    double gamma = 1.0;                          ///< global γ
    double gammaNearM = 500.0, gammaFarM = 3000.0; ///< distance mode: smooth near, stepped far
    glm::dvec2 lensCentreEnu{0.0};               ///< lens mode: stepped inside the lens
    double lensRadiusM = 500.0;
    double lensSoftnessM = 250.0;                 ///< width of the lens's soft edge
    std::array<glm::vec3, 6> terrainRamp{{{0.36f, 0.55f, 0.36f}, {0.62f, 0.72f, 0.42f}, {0.86f, 0.82f, 0.55f},
                                          {0.78f, 0.62f, 0.42f}, {0.66f, 0.56f, 0.50f}, {0.95f, 0.95f, 0.95f}}};
    double terrainPixelError = 3.0; ///< LOD: refine while a cell covers more pixels than this
    int maxUploadsPerFrame = 8;
    glm::vec3 towardsLightEnu{-0.4f, -0.6f, 0.7f};
    float ambient = 0.4f;
    glm::vec4 clearColor{0.92f, 0.94f, 0.96f, 1.0f};
};

struct FrameStats {
    std::uint32_t drawCalls = 0;
    std::uint64_t triangles = 0;
    std::uint32_t tilesNeeded = 0;   ///< in view and in an active LOA range
    std::uint32_t tilesResident = 0; ///< of those, on the GPU and drawn
    std::uint32_t tilesFailed = 0;   ///< tiles that failed validation (ever)
    std::size_t gpuBytes = 0;
    std::size_t cpuBytes = 0;
    bool complete = false; ///< every needed tile was drawn
    std::uint32_t activeLandmarks = 0; ///< enhanced landmarks (s > 1) in the uniform block
    std::uint32_t terrainTiles = 0;     ///< terrain tiles drawn
    std::uint64_t terrainTriangles = 0;
    double tessellationMs = 0.0;        ///< CPU step tessellation done this frame
};

/**
 * Renders a pack multi-scale into the framebuffer that is bound when render() is called.
 * The application owns the GL ES 3 context and the framebuffer.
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
    using TileErrorCallback = std::function<void(std::uint32_t tileIndex, const Error& error)>;

    static Result<std::unique_ptr<MapRenderer>> create(std::shared_ptr<const pack::PackReader> pack,
                                                       const MapOptions& options = {});
    ~MapRenderer();
    MapRenderer(const MapRenderer&) = delete;
    MapRenderer& operator=(const MapRenderer&) = delete;

    /** Fails (InvalidArgument) on range overrides of the wrong count or order. */
    Result<void> setOptions(const MapOptions& options);
    const MapOptions& options() const noexcept;
    void setCamera(const Camera& camera);
    const Camera& camera() const noexcept;
    void setTileErrorCallback(TileErrorCallback callback);

    /** Requests what the view needs, uploads what has been decoded, and draws one frame into
     *  the bound framebuffer's `width` x `height` viewport. */
    FrameStats render(int width, int height);

    /** Renders frames until every needed tile is drawn (headless snapshots), at most
     *  `maxFrames`; returns the last frame's stats. */
    FrameStats renderComplete(int width, int height, int maxFrames = 2000);

    /** Feature id under pixel (x right, y down from the top), 0 = nothing. Renders the id pass
     *  for the current camera into an internal framebuffer when needed. */
    std::uint32_t pick(int x, int y, int width, int height);

    /** The whole id buffer, RGBA8 rows top-down, RGB = 24-bit id (R high byte). Draws the
     *  id pass with every needed tile (like renderComplete). */
    std::vector<std::uint8_t> renderIds(int width, int height);

    /** The range in use for LOA `loa` (override or pack). */
    std::array<float, 4> loaRange(std::uint32_t loa) const;
    /** contribution(d) for a range: the CPU twin of loaContribution() in the shader. */
    static float contribution(const std::array<float, 4>& range, float distanceM);

    const pack::Manifest& manifest() const noexcept;

    /** The landmarks enhanced in the last frame (scale, displacement), most important first. */
    const std::vector<LandmarkState>& activeLandmarks() const noexcept;

    /** The bend in effect for the current camera (mid-animation when switching modes); the
     *  same one the shaders use. bendPoint(currentBend(), p) is where p is drawn. */
    Bend currentBend() const;

private:
    struct Impl;
    explicit MapRenderer(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> mImpl;
};

} // namespace loamap

// SPDX-License-Identifier: MIT
// The renderer's options, grouped by technique. MapRenderer::setOptions is the one place that
// validates them; the CLI and the C API only parse and forward (names in loamap/Names.h).
#pragma once

#include <loamap/Lenses.h>
#include <loamap/NonLinearView.h>

#include <glm/glm.hpp>

#include <array>
#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

namespace loamap {

/** How LOAs hand over inside their overlap (thesis 3.9.3). Values = LOAMAP_LOA_TRANSITION_*. */
enum class TransitionMode {
    Alpha = 0, ///< transparency blending, alpha = contribution
    Vertical =
        1, ///< appearing items grow from the ground, disappearing ones shrink to their parent
};
/** Terrain geometry: the smooth surface or stepped isocontours (thesis ch. 5). */
enum class TerrainMode { Smooth, Stepped };
/** Terrain colouring. Values = LOAMAP_TERRAIN_*. */
enum class TerrainStyle { Shaded = 0, Hypsometric = 1, Tinted = 2, Tanaka = 3 };
/** Where LOA distances are measured from (thesis 3.9.3: "relative to a given focus center"). */
enum class LodReference {
    Eye, ///< the camera
    /** LoaOptions::focusEnu, else the user's position (MapRenderer::setLocation), else the
     *  camera's look-at: detail stays around the focus. */
    Focus,
};
/** Where γ (smooth 0 .. stepped 1) comes from. Values = LOAMAP_GAMMA_*. */
enum class GammaMode { Global = 0, Distance = 1, Lens = 2 };

/** LOA selection and transitions (thesis 3.9.3). */
struct LoaOptions {
    TransitionMode transition = TransitionMode::Alpha;
    /** Show only the dominant LOA (no blending), at once. */
    bool snap = false;
    /** Ease to the dominant LOA when the camera rests, back to the cross-fade when it moves
     *  (thesis 3.9.3). Runs on the app's clock only (MapRenderer::update()), so renders
     *  driven without it stay as they are. */
    bool snapAtRest = true;
    float restSpeedFraction = 0.005f; ///< still: the eye moves < this * distance per frame
    float restSeconds = 0.3f;         ///< ... for this long before the snap starts
    float snapSeconds = 0.5f;         ///< the ease to the dominant LOA (back: half of it)
    /** Per-LOA validity ranges (d_start, d_fullStart, d_fullEnd, d_end) replacing the pack's;
     *  empty keeps the pack's. Must hold one ordered range per LOA when set. */
    std::vector<std::array<float, 4>> rangeOverrides;
    /** Each pass draws only the index ranges of the features it shows (weighed on the CPU as
     *  the vertex stage will); false draws whole tiles and lets the vertex stage cull. */
    bool featureRanges = true;
    /** A tile far away draws its coarser version (its rings and road lines simplified within
     *  a pixel where the tile comes nearest the eye, outlines narrower than that left out;
     *  LOAMAP_prisms tiles shown beyond LOA0) instead of itself; false: always itself. */
    bool farVersions = true;
    LodReference reference = LodReference::Eye;
    std::optional<glm::dvec3> focusEnu; ///< Focus: e.g. the car's GPS position (local metres)
    /** How lens edges cut (Lenses.h): whole features (default) or fragment by fragment. */
    LensCut lensCut = LensCut::Feature;
};

/** A task's say on one landmark (thesis 4.1): replaces what the pack holds for it. */
struct LandmarkOverride {
    std::uint32_t landmark = 0; ///< index in the pack's landmark table
    bool enabled = true;        ///< false: never enhanced
    std::optional<float> weight, dStartM, dEndM;
};

/** Landmark enhancement (thesis ch. 4). */
struct LandmarkOptions {
    bool enabled = true;
    int maxLandmarks = 16; ///< MaxLM: the most important landmarks in view (0..64)
    /** Replaces every landmark's d_start (metres, > 0); unset keeps the pack's. */
    std::optional<float> dStartOverrideM;
    /** Blend half-width eps as a fraction of (d_end - d_start) (thesis: 0.1), 0..0.5. */
    float epsilonFraction = 0.1f;
    float zeta = 2.0f;      ///< distortion zone radius zeta * s * r (> 1)
    bool clipBlocks = true; ///< clip generalized blocks inside zones (else squeeze them)
    /** Keep each enlarged landmark off the roads of the LOA shown where it stands and off the
     *  route's streets: pushed into its cell, else scaled less (landmarks/LandmarkCages.h). */
    bool cages = true;
    float breathing = 0.0f; ///< 0..1: > 0 lets landmarks still grow a little when approached
    /** Cap on s (>= 1). None by default: d_end bounds s as in the thesis (s <= d_end / d_start),
     *  and an endless top landmark keeps its projected size at any distance. A finite cap
     *  lets landmarks shrink as 1 / d beyond cap * d_start. */
    float maxScale = std::numeric_limits<float>::infinity();
    /** Largest change of a landmark's offset per frame, as a fraction of its s * r. */
    float maxOffsetStep = 0.1f;
    /** Per-landmark weight, interval and switch (later entries for the same landmark win). */
    std::vector<LandmarkOverride> overrides;
    /** With a route: landmarks within this distance (m) of its turns and ends rank above all
     *  others before the MaxLM selection (thesis 4.1: landmarks at decision points). 0: off. */
    float routeTurnBoostM = 150.0f;
};

/** The route overlay and its lenses (MapRenderer::setRoute; thesis 3.8.3, 3.9.2). */
struct RouteOverlayOptions {
    glm::vec4 colour{0.13f, 0.42f, 0.95f, 1.0f};
    float widthPx = 7.0f;     ///< ribbon width on screen
    float minWidthM = 6.0f;   ///< ... and never narrower than this on the ground
    float hiddenAlpha = 0.5f; ///< where buildings or blocks stand in front of it
    float liftM = 1.0f;       ///< above the ground it follows
    bool corridor = true;     ///< the corridor and destination lenses
    double corridorHalfWidthM = 40.0;
    double destinationRadiusM = 80.0;
    std::uint32_t corridorLoa = 0;
    double corridorSoftM = 0.0;
    int corridorPriority = 1000; ///< above other lenses
    /** Wayfinding choremes (Choremes.h): from where the blocks take over (LOA1's full start)
     *  to twice as far, the route fades into its schematic, drawn alone beyond. */
    bool choremes = false;
};

/** Non-linear views (thesis 4.5.3). */
struct ViewOptions {
    ViewMode mode = ViewMode::Perspective;
    std::optional<double> focusDistanceM; ///< s0 (>= 0); unset: ground distance to the look-at
    std::optional<double> bendRadiusM;    ///< R (> 1 m); unset: the preset (bendFor)
    /** α (0..180); unset: the preset (bendFor): bird's-eye pitch − 0.2 × fov, pedestrian 60°
     *  faded out from pitch 30° to 90°. */
    std::optional<double> bendAngleDeg;
    /** Seconds a change of `mode` takes to animate (>= 0; 0: immediate). */
    double transitionSeconds = 0.4;
};

/** Terrain (thesis ch. 5). */
struct TerrainOptions {
    TerrainMode mode = TerrainMode::Smooth;
    int levels = 10;                ///< isovalues: N levels (1..10000) over the terrain's range ...
    std::optional<double> stepM;    ///< ... or every step metres (> 0.01; wins when set)
    std::optional<double> isoBaseM; ///< base height (default: the terrain minimum)
    int indexEvery = 5;             ///< every k-th isoline is an index contour (0: none)
    TerrainStyle style = TerrainStyle::Hypsometric;
    GammaMode gammaMode = GammaMode::Global;
    double gamma = 1.0;                            ///< global γ, 0..1
    double gammaNearM = 500.0, gammaFarM = 3000.0; ///< distance mode: smooth near, stepped far
    glm::dvec2 lensCentreEnu{0.0};                 ///< lens mode: stepped inside the lens
    double lensRadiusM = 500.0;
    double lensSoftnessM = 250.0; ///< width of the lens's soft edge
    double pixelError = 3.0;      ///< LOD: refine while a cell covers more pixels than this
    /** Stepped mode: roads and areas are painted on the surface that is drawn (a top view of
     *  them, sampled by the terrain shader) instead of draped on the smooth one. */
    bool drape = true;
};

/** Tile streaming. */
struct StreamingOptions {
    std::size_t gpuBudgetBytes = 256u << 20; ///< vertex + index buffers of resident tiles
    std::size_t cpuBudgetBytes = 128u << 20; ///< decoded tiles waiting for upload
    /** Worker threads decoding tiles (>= 1). A change restarts the decoders (tiles reload). */
    int decodeThreads = 1;
    int maxUploadsPerFrame = 8; ///< >= 1
};

/** Depth cues (thesis 3.9.3). */
enum class DepthCues {
    Off,
    /** The low-end fallback: walls darken towards the ground they stand on (no extra pass). */
    Contact,
    /** Sun shadows from a depth map fitted to the view (blocks, buildings, landmarks and
     *  terrain cast and receive), and the contact shade. */
    Shadows,
};

/** Colours and light: the palette is data, read by the passes (thesis-like tourist map). */
struct MapStyle {
    /** By pack::FeatureKind: building, block, landmark, road, water, green, wood, terrain,
     *  ground (RGBA, 0..1). */
    std::array<glm::vec4, 9> kindColours = rgb8({{{226, 214, 196},
                                                  {222, 206, 182},
                                                  {196, 84, 64},
                                                  {252, 252, 248},
                                                  {140, 185, 225},
                                                  {176, 214, 150},
                                                  {110, 160, 100},
                                                  {200, 190, 160},
                                                  {235, 232, 224}}});
    /** Roads by style class (OSM class rank, 0 minor .. 8). */
    std::array<glm::vec4, 9> roadColours = rgb8({{{250, 250, 250},
                                                  {252, 252, 248},
                                                  {252, 248, 230},
                                                  {252, 240, 200},
                                                  {250, 215, 120},
                                                  {240, 160, 90},
                                                  {150, 150, 160},
                                                  {120, 170, 220},
                                                  {140, 185, 225}}});
    float outlineShade = 0.62f; ///< road outline (casing) colour = road colour * this
    /** Every road of the network is drawn at least this wide on screen (pixels; 0: only as
     *  wide as it is): far away a road's own width shrinks below a pixel and it would break
     *  up (thesis 3.8.3: roads are enlarged to stay legible). */
    float roadMinWidthPx = 1.5f;
    /** Shade buildings and blocks by height (heightLow at 0 m .. heightHigh at heightTopM). */
    bool colourByHeight = false;
    glm::vec3 heightLow{0.93f, 0.89f, 0.80f};
    glm::vec3 heightHigh{0.55f, 0.45f, 0.40f};
    float heightTopM = 80.0f;
    /** Terrain colour ramp, low to high. */
    std::array<glm::vec3, 6> terrainRamp{{{0.36f, 0.55f, 0.36f},
                                          {0.62f, 0.72f, 0.42f},
                                          {0.86f, 0.82f, 0.55f},
                                          {0.78f, 0.62f, 0.42f},
                                          {0.66f, 0.56f, 0.50f},
                                          {0.95f, 0.95f, 0.95f}}};
    glm::vec3 towardsLightEnu{-0.4f, -0.6f, 0.7f}; ///< normalised on use; also the sun's
    float ambient = 0.4f;
    DepthCues depthCues = DepthCues::Off;
    float shadowStrength = 0.6f;  ///< share of the direct light a sun shadow takes (0..1)
    float contactStrength = 0.3f; ///< how much darker a wall is at its foot (0..1)
    glm::vec4 clearColor{0.92f, 0.94f, 0.96f, 1.0f};
    /** The sky of the bent views (above their horizon): horizon to zenith, and the colour the
     *  far city fades into: no fog within D = fogDistanceFactor camera distances, 63 % at 2 D
     *  (0: no fog). */
    glm::vec4 skyHorizon{0.90f, 0.93f, 0.96f, 1.0f};
    glm::vec4 skyZenith{0.55f, 0.70f, 0.88f, 1.0f};
    float fogDistanceFactor = 1.5f;
    /** Draw the ground (kind colour 8) under a pack without terrain, over the pack's extent,
     *  so gaps between blocks and landmark squeeze zones show ground, not the clear colour. */
    bool ground = true;

    /** Opaque colours from 8-bit RGB triples. */
    static std::array<glm::vec4, 9> rgb8(const std::array<std::array<int, 3>, 9> &c) {
        std::array<glm::vec4, 9> out{};
        for (std::size_t i = 0; i < c.size(); ++i)
            out[i] = glm::vec4(float(c[i][0]), float(c[i][1]), float(c[i][2]), 255.0f) / 255.0f;
        return out;
    }
};

/** Names on the map: shaped offline, placed every frame in screen space. */
struct LabelOptions {
    bool enabled = true;
    float sizePx = 14.0f;          ///< glyph em size on screen (CSS pixels; >= 12 legible)
    float devicePixelRatio = 1.0f; ///< pixels per CSS pixel of the framebuffer
    glm::vec4 fill{0.16f, 0.16f, 0.20f, 1.0f};
    glm::vec4 halo{1.0f, 1.0f, 1.0f, 0.92f};
    float haloPx = 2.0f;      ///< outline width (CSS px)
    float fadeSeconds = 0.3f; ///< fade in and out on the app's clock (none without update())
    float repeatPx = 250.0f;  ///< a long road's label every this many CSS px
    float maxTurnDeg = 45.0f; ///< a road label's summed turn within a glyph's window
    float gridPx = 25.0f;     ///< the collision grid's cell
    float paddingPx = 2.0f;   ///< kept free around every glyph
    /** Points of interest: icon + name (the pack's POIs). */
    bool pois = true;
    float iconSizePx = 18.0f; ///< POI icon size (CSS px)
    glm::vec4 poiFill{0.25f, 0.25f, 0.30f, 1.0f};
    glm::vec4 poiHalo{1.0f, 1.0f, 1.0f, 0.92f};
    /** POI icons by group: food and drink, shops, health, transport, sights and culture,
     *  leisure, services (loamap::poiIconGroup). */
    std::array<glm::vec4, 7> iconColours{{{0.85f, 0.45f, 0.10f, 1.0f},
                                          {0.55f, 0.30f, 0.70f, 1.0f},
                                          {0.80f, 0.15f, 0.20f, 1.0f},
                                          {0.15f, 0.40f, 0.80f, 1.0f},
                                          {0.55f, 0.35f, 0.20f, 1.0f},
                                          {0.20f, 0.55f, 0.25f, 1.0f},
                                          {0.35f, 0.40f, 0.45f, 1.0f}}};
    /** A POI shows while the area it serves (a radius of 15 m x 2^(rank / 48)) spans at least
     *  this many CSS px on screen: minor POIs leave first as the camera rises. */
    float poiServedPx = 40.0f;
    /** Drawn POI icons keep at least this far apart (CSS px, centre to centre): the density
     *  cap, at most 2 / sqrt(3) (1.16) POIs per square of this side. */
    float poiSpacingPx = 100.0f;
    /** The pack's attribution (its sources' notices) in the bottom-right corner. */
    bool attribution = true;
};

struct MapOptions {
    LoaOptions loa;
    LandmarkOptions landmarks;
    ViewOptions view;
    TerrainOptions terrain;
    StreamingOptions streaming;
    MapStyle style;
    RouteOverlayOptions route;
    LabelOptions labels;
};

} // namespace loamap

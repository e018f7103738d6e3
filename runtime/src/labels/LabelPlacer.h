// SPDX-License-Identifier: MIT
// Label placement, every frame in screen space after the deformation chain: road
// names along their projected centrelines (centred by arc length, each glyph on the tangent,
// flipped upright, rejected where the path turns too much under a glyph, repeated along long
// roads), landmark names above the scaled and displaced landmark, place and water names at
// their points. Priorities: labels already shown, then landmarks, places, roads by class and
// length, water. Points of interest: an icon with the name beside it, thinned by rank with
// distance and by a density cap; the app's markers: an image with an optional text, placed
// first. The pack's attribution sits in the bottom-right corner. Collisions in one screen
// grid; fades in and out. Pure (no GL).
#pragma once

#include "labels/CollisionGrid.h"
#include "terrain/TerrainPass.h"

#include <loamap/Landmarks.h>
#include <loamap/MapOptions.h>
#include <loamap/pack/Manifest.h>

#include <glm/glm.hpp>

#include <array>
#include <chrono>
#include <functional>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

namespace loamap {

/** A glyph's colours: label text, POI names, the attribution, POI icons of group g
 *  (kGlyphIcon + g: LabelOptions::iconColours). */
inline constexpr std::uint8_t kGlyphText = 0, kGlyphPoiText = 1, kGlyphAttribution = 2,
                              kGlyphIcon = 3;
/** The colour group of a POI category's icon (LabelOptions::iconColours). */
int poiIconGroup(pack::PoiCategory category);

/** A glyph to draw: its centre (window pixels, y down), rotation (radians, clockwise on
 *  screen from +x), scale (screen px per atlas px) and opacity. */
struct PlacedGlyph {
    glm::vec2 centrePx{0.0f};
    float angleRad = 0.0f;
    float scale = 1.0f;
    std::uint16_t glyph = 0;
    float opacity = 1.0f;
    std::uint8_t style = kGlyphText; ///< its colours (LabelPass)
};

inline constexpr std::uint32_t kNoIndex = 0xFFFFFFFFu;

/** An app's marker as the placer sees it: its point drawn (ENU, on the ground), its image's
 *  size in CSS pixels and anchor (0..1 of the image: the pixel that sits on the point). */
struct MarkerCandidate {
    std::uint32_t id = 0;
    glm::dvec3 pointEnu{0.0};
    int widthPx = 0, heightPx = 0;
    glm::vec2 anchor{0.5f, 1.0f};
    std::string text;
    int priority = 0;
    bool alwaysOnTop = false; ///< drawn whatever it overlaps (else hidden by higher markers)
};

/** A marker image to draw: the marker, its rectangle (window px, y down) and opacity. */
struct PlacedImage {
    std::uint32_t marker = 0;
    std::array<float, 4> rectPx{};
    float opacity = 1.0f;
};

struct PlacedLabel {
    /** Index in the manifest's labels; contour labels: 0x80000000 | their anchor's id. */
    std::uint32_t label = 0;
    pack::LabelKind kind = pack::LabelKind::Road;
    std::string text;
    std::array<float, 4> bboxPx{}; ///< x0, y0, x1, y1 (y down)
    std::vector<std::array<float, 4>> glyphBoxesPx;
    std::vector<float> glyphAnglesRad; ///< each glyph's baseline from +x (y down); |a| <= 90°
    float opacity = 1.0f;
    std::uint32_t poi = kNoIndex;    ///< index in the manifest's POIs
    std::uint32_t marker = kNoIndex; ///< the marker's id (markers: label = kMarkerSlot | id)
    std::array<float, 4> iconPx{};   ///< POIs: the icon's box; markers: the image
};
/** Slot ids of markers in PlacedLabel::label (they fade like labels). */
inline constexpr std::uint32_t kMarkerSlot = 0x40000000u;

/** One placement of a label: its glyphs, their padded boxes (what collides) and their own. */
struct LabelLayout {
    std::uint32_t id = 0;
    pack::LabelKind kind = pack::LabelKind::Road;
    std::string text;
    std::vector<PlacedGlyph> glyphs;
    std::vector<std::array<float, 4>> boxes, tight; ///< of the glyphs with a bitmap
    std::vector<float> tightAngles;                 ///< their angles
    std::array<float, 4> bbox{1e30f, 1e30f, -1e30f, -1e30f};
    std::uint32_t poi = kNoIndex, marker = kNoIndex;
    std::array<float, 4> icon{}; ///< the POI's icon or the marker's image
};

struct LabelFrame {
    std::vector<PlacedGlyph> glyphs;
    std::vector<PlacedImage> images; ///< marker images, below the glyphs
    std::vector<PlacedLabel> labels;
    std::size_t candidates = 0;           ///< labels with a position on screen this frame
    std::array<float, 4> attributionPx{}; ///< the attribution's box (empty: none drawn)
    double placementMs = 0.0;
};

/** What a frame places beside the pack's labels. */
struct LabelExtras {
    std::span<const MarkerCandidate> markers;
    bool attribution = true; ///< the pack's attribution in the bottom-right corner
    /** The corner's notices (several packs: every pack's); empty: the pack's own. */
    std::span<const pack::Notice> notices;
};

/** World point (drawn position, ENU) to window pixels (y down); false behind the camera. */
using ProjectFn = std::function<bool(const glm::dvec3 &pointEnu, glm::dvec2 &pixel)>;

class LabelPlacer {
  public:
    explicit LabelPlacer(const pack::Manifest &manifest);

    /** Places this frame's labels. `timeS`: the app's clock (fades), or nothing: placed
     *  labels show at once and dropped ones vanish. `landmarks`: this frame's enhanced ones. */
    LabelFrame place(const ProjectFn &project, int width, int height, const LabelOptions &options,
                     std::optional<double> timeS, std::span<const LandmarkState> landmarks,
                     std::span<const ContourLabelAnchor> contours = {},
                     const LabelExtras &extras = {});

    /** place() in its three steps, so that several packs share one placement: each placer
     *  lays out its candidates through its own projection (gather), placeTogether places
     *  them all in one priority order in one grid (the first placer's attribution and
     *  markers first, through `firstProject`), and each placer's frame comes from finish.
     *  The options, size and clock are the same for every placer of one frame. */
    void gather(const ProjectFn &project, int width, int height, const LabelOptions &options,
                std::optional<double> timeS, std::span<const LandmarkState> landmarks,
                std::span<const ContourLabelAnchor> contours = {});
    static void placeTogether(std::span<LabelPlacer *const> placers, const ProjectFn &firstProject,
                              const LabelExtras &extras);
    LabelFrame finish();

    /** Road labels along `routeM` (local metres) rank first (after the labels shown); empty
     *  clears them. A road label is on the route when half its points lie within 25 m of it. */
    void setRoute(std::span<const glm::dvec2> routeM);
    bool onRoute(std::uint32_t label) const { return label < mOnRoute.size() && mOnRoute[label]; }

  private:
    // Where one label stands in the priority order (LabelOrder.cpp).
    struct Priority {
        bool shown = false, route = false; // shown last frame; a street of the route
        int kind = 0, rank = 0;
        float advancePx = 0.0f;
    };
    // One frame's candidates, from gather to finish (slots may point into `dynamic`).
    struct Pending {
        LabelFrame frame;
        std::chrono::steady_clock::time_point start;
        const LabelOptions *options = nullptr;
        int width = 0, height = 0;
        std::optional<double> timeS;
        float dt = 0.0f, step = 1.0f;     // seconds since the last frame; a fade's share of them
        std::vector<pack::Label> dynamic; // this frame's altitude labels
        std::vector<const pack::Label *> slots;
        std::vector<std::uint32_t> ids;                // by slot: what fades remember a label by
        std::vector<Priority> priorities;              // by slot
        std::vector<std::vector<LabelLayout>> layouts; // by slot: this frame's placements
        std::unordered_map<std::uint32_t, std::uint32_t> slotOf;      // by id
        std::unordered_map<std::uint32_t, std::array<float, 4>> seen; // by id: the first bbox
        // What is drawn, in priority order: (id, layouts); next frame's opacities.
        std::vector<std::pair<std::uint32_t, std::vector<const LabelLayout *>>> drawn;
        std::unordered_map<std::uint32_t, float> next;
    } mPending;
    bool inFrame(const std::array<float, 4> &b) const {
        return b[0] >= 0.0f && b[1] >= 0.0f && b[2] <= float(mPending.width) &&
               b[3] <= float(mPending.height);
    }
    /** A label moving towards the frame's edge starts fading out a fade's travel before it
     *  would cross it, so it is gone, not cut, when it gets there. */
    bool leaving(std::uint32_t slot, const LabelLayout &layout) const;
    Priority priority(std::uint32_t slot) const;

    const pack::Manifest &mManifest;
    std::unordered_map<std::uint32_t, float> mOpacity; // labels shown or fading
    std::optional<double> mLastTimeS;
    std::unordered_map<std::uint32_t, LabelLayout> mLast;          // last drawn, by label
    std::unordered_map<std::uint32_t, std::array<float, 4>> mSeen; // last frame's first bbox
    std::vector<bool> mOnRoute;                                    // by label
    // The pack's digit template (a LabelKind::Contour label): glyph and advance by character.
    std::unordered_map<char, std::pair<std::uint16_t, float>> mDigits;
    // The pack's charset (a LabelKind::Charset label): glyph and advance by codepoint.
    std::unordered_map<std::uint32_t, std::pair<std::uint16_t, float>> mCharset;
    std::vector<std::uint32_t> mPoiOfLabel; // by label: its POI, or kNoIndex
    labels::CollisionGrid mGrid;            // reused every frame
    /** `utf8` laid out from the charset (characters it lacks left out) as a label. */
    pack::Label charsetLabel(const std::string &utf8) const;
    /** What goes into the grid before any label: the attribution, then the markers by
     *  priority (PointLayouts.cpp). */
    void placeFixed(LabelFrame &frame, labels::CollisionGrid &grid, const ProjectFn &project,
                    int width, int height, const LabelOptions &o, const LabelExtras &extras) const;
};

} // namespace loamap

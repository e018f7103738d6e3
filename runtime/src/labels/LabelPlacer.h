// SPDX-License-Identifier: MIT
// Label placement, every frame in screen space after the deformation chain: road
// names along their projected centrelines (centred by arc length, each glyph on the tangent,
// flipped upright, rejected where the path turns too much under a glyph, repeated along long
// roads), landmark names above the scaled and displaced landmark, place and water names at
// their points. Priorities: labels already shown, then landmarks, places, roads by class and
// length, water. Collisions in a screen grid; fades in and out. Pure (no GL).
#pragma once

#include "terrain/TerrainPass.h"

#include <loamap/Landmarks.h>
#include <loamap/MapOptions.h>
#include <loamap/pack/Manifest.h>

#include <glm/glm.hpp>

#include <array>
#include <functional>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

namespace loamap {

/** A glyph to draw: its centre (window pixels, y down), rotation (radians, clockwise on
 *  screen from +x), scale (screen px per atlas px) and opacity. */
struct PlacedGlyph {
    glm::vec2 centrePx{0.0f};
    float angleRad = 0.0f;
    float scale = 1.0f;
    std::uint16_t glyph = 0;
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
};

/** One placement of a label: its glyphs, their padded boxes (what collides) and their own. */
struct LabelLayout {
    std::uint32_t id = 0;
    pack::LabelKind kind = pack::LabelKind::Road;
    std::string text;
    std::vector<PlacedGlyph> glyphs;
    std::vector<std::array<float, 4>> boxes, tight; ///< of the glyphs with a bitmap
    std::vector<float> tightAngles;                 ///< their angles
    std::array<float, 4> bbox{1e30f, 1e30f, -1e30f, -1e30f};
};

struct LabelFrame {
    std::vector<PlacedGlyph> glyphs;
    std::vector<PlacedLabel> labels;
    std::size_t candidates = 0; ///< labels with a position on screen this frame
    double placementMs = 0.0;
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
                     std::span<const ContourLabelAnchor> contours = {});

    /** Road labels along `routeM` (local metres) rank first (after the labels shown); empty
     *  clears them. A road label is on the route when half its points lie within 25 m of it. */
    void setRoute(std::span<const glm::dvec2> routeM);
    bool onRoute(std::uint32_t label) const { return label < mOnRoute.size() && mOnRoute[label]; }

  private:
    const pack::Manifest &mManifest;
    std::unordered_map<std::uint32_t, float> mOpacity; // labels shown or fading
    std::optional<double> mLastTimeS;
    std::unordered_map<std::uint32_t, LabelLayout> mLast;          // last drawn, by label
    std::unordered_map<std::uint32_t, std::array<float, 4>> mSeen; // last frame's first bbox
    std::vector<bool> mOnRoute;                                    // by label
    // The pack's digit template (a LabelKind::Contour label): glyph and advance by character.
    std::unordered_map<char, std::pair<std::uint16_t, float>> mDigits;
};

} // namespace loamap

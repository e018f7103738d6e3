// SPDX-License-Identifier: MIT
// What tests and the in-tree tools read from a MapRenderer beyond the app API: frames rendered
// until every tile is drawn, the whole id buffer, the LOA ranges and the contribution function,
// the enhanced landmarks, the labels drawn, the bend in effect, the LOA distance reference.
// A friend of MapRenderer reading its Impl (MapLibre's render tests read metrics the same way);
// part of loamap_testing, never installed.
#pragma once

#include <loamap/Landmarks.h>
#include <loamap/MapRenderer.h>
#include <loamap/NonLinearView.h>
#include <loamap/pack/Manifest.h>

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace loamap::testing {

/** A label drawn in the last frame: window pixels, y down. */
struct DrawnLabel {
    std::uint32_t label = 0; ///< index in the manifest's labels
    std::string text;
    pack::LabelKind kind = pack::LabelKind::Road;
    std::array<float, 4> bboxPx{};
    std::vector<std::array<float, 4>> glyphsPx; ///< one box per drawn glyph
    /** Each glyph's baseline angle from +x in degrees (y down; upright: within ±90). */
    std::vector<float> glyphAnglesDeg;
    float opacity = 1.0f;
    /** "road", "landmark", "place", "water", "contour", "poi" or "marker". */
    std::string kindName;
    std::string category; ///< POIs: their category (pack::poiCategoryName)
    std::uint32_t poi = 0xFFFFFFFFu, marker = 0xFFFFFFFFu; ///< POI index, marker id
    std::array<float, 4> iconPx{}; ///< POIs: the icon's box; markers: the image
    std::uint32_t pack = 0;        ///< whose label: its place in MapRenderer::packs()
};

/**
 * Reads a renderer's state for tests and tools: `inspect(map).renderIds(w, h)`.
 * Thread rules: those of MapRenderer (the thread whose GL context is current). Keeps `map` by
 * reference.
 */
class RendererInspector {
  public:
    explicit RendererInspector(MapRenderer &map) : mMap(map) {}

    /** Renders frames until every needed tile is drawn and no decode is pending (headless
     *  snapshots), at most `maxFrames`; returns the last frame's stats. */
    FrameStats renderComplete(int width, int height, int maxFrames = 2000);
    /** Renders frames until one is settled (every tile drawn, landmarks, labels and snaps at
     *  rest): the same picture however the tiles arrived. At most `maxFrames`. */
    FrameStats renderSettled(int width, int height, int maxFrames = 4000);

    /** The whole id buffer, RGBA8 rows top-down, RGB = 24-bit id (R high byte). Draws the
     *  id pass with every needed tile (like renderComplete). Changes no animation state. */
    std::vector<std::uint8_t> renderIds(int width, int height);

    /** The range in use for LOA `loa` (override or pack). */
    std::array<float, 4> loaRange(std::uint32_t loa) const;
    /** contribution(d) for a range: the CPU twin of loaContribution() in the shader. */
    static float contribution(const std::array<float, 4> &range, float distanceM);

    /** The landmarks enhanced in the last frame (scale, displacement), most important first.
     *  With several packs, `pack` (its place in packs()): that pack's, in its own frame. */
    const std::vector<LandmarkState> &activeLandmarks(std::uint32_t pack = 0) const noexcept;
    /** A feature's deformation this frame (landmarks/DeformationTexture.h): translation x, y
     *  (m), scale, and for a block the zone that may clip it (0: none); of pack `pack`. */
    std::array<float, 4> deformation(std::uint32_t featureId, std::uint32_t pack = 0) const;

    /** The labels drawn in the last rendered frame, every pack's (the first pack's first). */
    std::vector<DrawnLabel> drawnLabels() const;
    /** How many times the drape texture (stepped terrain) was drawn: frames whose draws did
     *  not change reuse it. */
    std::uint64_t drapeRenders() const;
    /** How many times the sun's depth map was drawn (style.depth_cues shadows): frames whose
     *  draws did not change reuse it. */
    std::uint64_t shadowRenders() const;
    /** The attribution's box in the last frame (x0, y0, x1, y1 px; all 0: none drawn). */
    std::array<float, 4> attributionPx() const;

    /** The bend in effect for the current camera (mid-animation when switching modes); the
     *  same one the shaders use. bendPoint(currentBend(), p) is where p is drawn. With several
     *  packs, `pack` (its place in packs()): the bend that pack's renderer drew the last frame
     *  with, in its own frame. */
    Bend currentBend(std::uint32_t pack = 0) const;

    /** Where LOA distances are measured from this frame: the eye, or (LodReference::Focus)
     *  the focus point or look-at. */
    glm::dvec3 loaReference() const;

  private:
    MapRenderer &mMap;
};

/** `RendererInspector(map)`: reads as `inspect(map).renderComplete(w, h)`. */
inline RendererInspector inspect(MapRenderer &map) { return RendererInspector(map); }

} // namespace loamap::testing

// SPDX-License-Identifier: MIT
// What label placement measures on screen: the collision grid, a projected polyline with its
// arc lengths, a glyph's rotated box. Private to labels/.
#pragma once

#include "labels/CollisionGrid.h"
#include "labels/LabelPlacer.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <vector>

namespace loamap::labels {

inline constexpr float kPi = 3.14159265358979f;

// A screen polyline with cumulative arc lengths.
struct Path {
    std::vector<glm::vec2> p;
    std::vector<float> s;
    float length() const { return s.empty() ? 0.0f : s.back(); }
    // Point and unit tangent at arc length a (clamped).
    void at(float a, glm::vec2 &point, glm::vec2 &tangent) const {
        std::size_t i = std::size_t(std::upper_bound(s.begin(), s.end(), a) - s.begin());
        i = std::clamp<std::size_t>(i, 1, p.size() - 1);
        const float seg = std::max(s[i] - s[i - 1], 1e-6f);
        const float t = std::clamp((a - s[i - 1]) / seg, 0.0f, 1.0f);
        point = glm::mix(p[i - 1], p[i], t);
        tangent = (p[i] - p[i - 1]) / seg;
    }
    // Summed absolute turn (radians) of the vertices within [a0, a1].
    float turn(float a0, float a1) const {
        float sum = 0.0f;
        for (std::size_t i = 1; i + 1 < p.size(); ++i) {
            if (s[i] < a0 || s[i] > a1) continue;
            const glm::vec2 u = p[i] - p[i - 1], v = p[i + 1] - p[i];
            if (glm::length(u) < 1e-4f || glm::length(v) < 1e-4f) continue;
            sum += std::abs(std::atan2(u.x * v.y - u.y * v.x, glm::dot(u, v)));
        }
        return sum;
    }
};

inline void addGlyph(LabelLayout &out, const pack::GlyphInfo &g, glm::vec2 centre, float angle,
                     float scale, std::uint16_t index, float pad, std::uint8_t style = kGlyphText) {
    out.glyphs.push_back({centre, angle, scale, index, 1.0f, style});
    // The rotated glyph rectangle's bounds.
    const float hw = 0.5f * g.width * scale, hh = 0.5f * g.height * scale;
    const float c = std::abs(std::cos(angle)), s = std::abs(std::sin(angle));
    const float ex = hw * c + hh * s + pad, ey = hw * s + hh * c + pad;
    const std::array<float, 4> b{centre.x - ex, centre.y - ey, centre.x + ex, centre.y + ey};
    if (g.width > 0 && g.height > 0) {
        out.boxes.push_back(b);
        out.tight.push_back({b[0] + pad, b[1] + pad, b[2] - pad, b[3] - pad});
        out.tightAngles.push_back(angle);
    }
    out.bbox = {std::min(out.bbox[0], b[0]), std::min(out.bbox[1], b[1]),
                std::max(out.bbox[2], b[2]), std::max(out.bbox[3], b[3])};
}

// The glyph's bitmap centre relative to its pen position, in atlas pixels (x right, y up).
inline glm::vec2 bitmapCentre(const pack::GlyphInfo &g) {
    return {float(g.left) + 0.5f * g.width, float(g.top) - 0.5f * g.height};
}

/** A glyph run laid out horizontally from `origin` (pen position, window px, y down). */
void addRun(LabelLayout &out, std::span<const pack::LabelGlyph> glyphs,
            const pack::GlyphAtlas &atlas, glm::vec2 origin, float scale, float pad,
            std::uint8_t style);

/** The radius of the area a POI of `rank` serves: 15 m x 2^(rank / 48) (rank 0: 15 m, 96:
 *  60 m, 192: 240 m). The placer shows it while this spans LabelOptions::poiServedPx. */
double poiServedRadiusM(std::uint8_t rank);

/** A POI: its icon centred at `px` (iconScale screen px per atlas px), its name to the right. */
void layoutPoi(LabelLayout &out, const pack::Label &l, const pack::Poi &poi,
               const pack::GlyphAtlas &atlas, glm::vec2 px, float textScale, float iconScale,
               float pad);

/** A marker: its image with its anchor at `px` (CSS px x dpr), its text (a charset label, may
 *  be null) centred below. */
void layoutMarker(LabelLayout &out, const MarkerCandidate &m, const pack::Label *text,
                  const pack::GlyphAtlas &atlas, glm::vec2 px, float dpr, float textScale,
                  float pad);

} // namespace loamap::labels

// SPDX-License-Identifier: MIT
// The layouts of points of interest, markers and the attribution (LabelGeometry.h).
#include "labels/LabelGeometry.h"

#include <algorithm>
#include <cmath>

namespace loamap {

int poiIconGroup(pack::PoiCategory c) {
    using C = pack::PoiCategory;
    switch (c) {
    case C::Restaurant:
    case C::FastFood:
    case C::Cafe:
    case C::Bar:
    case C::Nightlife:
        return 0;
    case C::Supermarket:
    case C::Shop:
        return 1;
    case C::Pharmacy:
    case C::Hospital:
    case C::Doctor:
        return 2;
    case C::Fuel:
    case C::Parking:
    case C::BusStop:
    case C::TramStop:
    case C::Station:
    case C::Subway:
    case C::Taxi:
    case C::Bicycle:
    case C::Ferry:
    case C::Airport:
        return 3;
    case C::Museum:
    case C::Attraction:
    case C::Viewpoint:
    case C::Information:
    case C::Theatre:
    case C::Library:
    case C::PlaceOfWorship:
    case C::Monument:
        return 4;
    case C::Park:
    case C::Playground:
    case C::Sports:
        return 5;
    default:
        return 6;
    }
}

namespace labels {

double poiServedRadiusM(std::uint8_t rank) { return 15.0 * std::exp2(double(rank) / 48.0); }

void layoutPoi(LabelLayout &out, const pack::Label &l, const pack::Poi &poi,
               const pack::GlyphAtlas &atlas, glm::vec2 px, float textScale, float iconScale,
               float pad) {
    const pack::GlyphInfo &icon = atlas.glyphs[poi.iconGlyph];
    addGlyph(out, icon, px, 0.0f, iconScale, poi.iconGlyph, pad,
             std::uint8_t(kGlyphIcon + poiIconGroup(poi.category)));
    out.icon = out.bbox;
    // The name to the right of the icon, centred on it.
    const float gap = 0.25f * atlas.emPx * textScale;
    const glm::vec2 origin(out.icon[2] + gap, px.y + 0.33f * atlas.emPx * textScale);
    addRun(out, l.glyphs, atlas, origin, textScale, pad, kGlyphPoiText);
}

void addRun(LabelLayout &out, std::span<const pack::LabelGlyph> glyphs,
            const pack::GlyphAtlas &atlas, glm::vec2 origin, float scale, float pad,
            std::uint8_t style) {
    for (const pack::LabelGlyph &g : glyphs) {
        const pack::GlyphInfo &gi = atlas.glyphs[g.glyph];
        const glm::vec2 bc = bitmapCentre(gi);
        addGlyph(out, gi, origin + glm::vec2((g.xPx + bc.x) * scale, -(g.yPx + bc.y) * scale), 0.0f,
                 scale, g.glyph, pad, style);
    }
}

void layoutMarker(LabelLayout &out, const MarkerCandidate &m, const pack::Label *text,
                  const pack::GlyphAtlas &atlas, glm::vec2 px, float dpr, float textScale,
                  float pad) {
    const float w = float(m.widthPx) * dpr, h = float(m.heightPx) * dpr;
    const float x0 = px.x - m.anchor.x * w, y0 = px.y - m.anchor.y * h;
    out.icon = {x0, y0, x0 + w, y0 + h};
    out.boxes.push_back({x0 - pad, y0 - pad, x0 + w + pad, y0 + h + pad});
    out.tight.push_back(out.icon);
    out.tightAngles.push_back(0.0f);
    out.bbox = out.boxes.back();
    if (!text || text->glyphs.empty()) return;
    // The text centred below the image.
    const glm::vec2 origin(0.5f * (x0 + x0 + w) - 0.5f * text->advancePx * textScale,
                           y0 + h + 0.9f * atlas.emPx * textScale);
    addRun(out, text->glyphs, atlas, origin, textScale, pad, kGlyphPoiText);
}

} // namespace labels

void LabelPlacer::placeFixed(LabelFrame &frame, labels::CollisionGrid &grid,
                             const ProjectFn &project, int width, int height, const LabelOptions &o,
                             const LabelExtras &extras) const {
    const pack::GlyphAtlas &atlas = mManifest.glyphs;
    const float dpr = std::max(o.devicePixelRatio, 0.1f), pad = o.paddingPx * dpr;
    const float em = std::max(atlas.emPx, 1.0f);
    auto emit = [&](const LabelLayout &lay) {
        for (const auto &b : lay.boxes)
            grid.insert(b);
        frame.glyphs.insert(frame.glyphs.end(), lay.glyphs.begin(), lay.glyphs.end());
    };
    // The attribution: the notices on one line, " · " between them, right-aligned in the
    // bottom-right corner as MapLibre's attribution control sits, at 0.8 of the label size,
    // smaller (down to 0.55) where the viewport is narrow; notices that still do not fit are
    // left off from the end (the first, the map data's licence, always stays).
    std::vector<std::string> notices;
    for (const pack::Notice &n : extras.notices.empty()
                                     ? std::span<const pack::Notice>(mManifest.attribution)
                                     : extras.notices)
        if (n.onMap) notices.push_back(n.text);
    if (o.attribution && extras.attribution && !notices.empty()) {
        const float room = float(width) - 12.0f * dpr;
        const float full = 0.8f * o.sizePx * dpr / em, least = 0.55f * o.sizePx * dpr / em;
        pack::Label line;
        float s = full;
        for (std::size_t n = notices.size(); n >= 1; --n) {
            std::string text = notices[0];
            for (std::size_t k = 1; k < n; ++k)
                text += " \u00B7 " + notices[k];
            line = charsetLabel(text);
            s = std::min(full, room / std::max(line.advancePx, 1.0f));
            if (s >= least) break;
        }
        s = std::max(s, least);
        LabelLayout lay;
        labels::addRun(lay, line.glyphs, atlas,
                       {float(width) - 6.0f * dpr - line.advancePx * s,
                        float(height) - 4.0f * dpr - 0.25f * em * s},
                       s, pad, kGlyphAttribution);
        emit(lay);
        if (!lay.glyphs.empty()) frame.attributionPx = lay.bbox;
    }
    // Markers, the highest priority first: always-on-top ones whatever they overlap, the
    // others where nothing placed before them is.
    std::vector<const MarkerCandidate *> order;
    for (const MarkerCandidate &m : extras.markers)
        order.push_back(&m);
    std::stable_sort(order.begin(), order.end(),
                     [](auto *a, auto *b) { return a->priority > b->priority; });
    const float textScale = o.sizePx * dpr / em;
    for (const MarkerCandidate *m : order) {
        glm::dvec2 px;
        if (!project(m->pointEnu, px)) continue;
        const pack::Label text = charsetLabel(m->text);
        LabelLayout lay;
        labels::layoutMarker(lay, *m, m->text.empty() ? nullptr : &text, atlas, glm::vec2(px), dpr,
                             textScale, pad);
        const auto &b = lay.bbox;
        if (b[2] < 0.0f || b[0] > float(width) || b[3] < 0.0f || b[1] > float(height)) continue;
        if (!m->alwaysOnTop &&
            !std::all_of(lay.boxes.begin(), lay.boxes.end(),
                         [&](const std::array<float, 4> &x) { return grid.free(x); }))
            continue;
        emit(lay);
        frame.images.push_back({m->id, lay.icon, 1.0f});
        PlacedLabel pl;
        pl.label = kMarkerSlot | (m->id & (kMarkerSlot - 1));
        pl.kind = pack::LabelKind::Charset;
        pl.text = m->text, pl.bboxPx = lay.bbox;
        pl.glyphBoxesPx = lay.tight, pl.glyphAnglesRad = lay.tightAngles;
        pl.marker = m->id, pl.iconPx = lay.icon;
        frame.labels.push_back(std::move(pl));
    }
}

} // namespace loamap

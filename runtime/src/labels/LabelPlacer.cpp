// SPDX-License-Identifier: MIT
#include "LabelPlacer.h"

#include "labels/LabelGeometry.h"

#include <loamap/Planar.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace loamap {

using namespace labels;
using Layout = LabelLayout;

namespace {

// UTF-8 to codepoints (invalid bytes skipped: the pack's text was cleaned offline).
std::vector<std::uint32_t> codepoints(const std::string &s) {
    std::vector<std::uint32_t> out;
    for (std::size_t i = 0; i < s.size();) {
        const auto c = std::uint8_t(s[i]);
        const int n = c < 0x80         ? 1
                      : (c >> 5) == 6  ? 2
                      : (c >> 4) == 14 ? 3
                      : (c >> 3) == 30 ? 4
                                       : 0;
        if (n == 0 || i + std::size_t(n) > s.size()) {
            ++i;
            continue;
        }
        std::uint32_t cp = n == 1 ? c : c & (0x7F >> n);
        for (int k = 1; k < n; ++k)
            cp = cp << 6 | (std::uint8_t(s[i + std::size_t(k)]) & 0x3F);
        out.push_back(cp);
        i += std::size_t(n);
    }
    return out;
}

} // namespace

LabelPlacer::LabelPlacer(const pack::Manifest &m) : mManifest(m) {
    mPoiOfLabel.assign(m.labels.size(), kNoIndex);
    for (std::uint32_t i = 0; i < m.pois.size(); ++i)
        mPoiOfLabel[m.pois[i].label] = i;
    for (const pack::Label &l : m.labels) {
        if (l.kind == pack::LabelKind::Charset) {
            const std::vector<std::uint32_t> cps = codepoints(l.text);
            if (cps.size() != l.glyphs.size()) continue;
            for (std::size_t i = 0; i < cps.size(); ++i) {
                const float next = i + 1 < cps.size() ? l.glyphs[i + 1].xPx : l.advancePx;
                mCharset[cps[i]] = {l.glyphs[i].glyph, next - l.glyphs[i].xPx};
            }
        }
        if (l.kind != pack::LabelKind::Contour || l.glyphs.size() != l.text.size()) continue;
        for (std::size_t i = 0; i < l.glyphs.size(); ++i) {
            const float next = i + 1 < l.glyphs.size() ? l.glyphs[i + 1].xPx : l.advancePx;
            mDigits[l.text[i]] = {l.glyphs[i].glyph, next - l.glyphs[i].xPx};
        }
    }
}

pack::Label LabelPlacer::charsetLabel(const std::string &utf8) const {
    pack::Label l;
    l.text = utf8;
    float pen = 0.0f;
    for (std::uint32_t cp : codepoints(utf8)) {
        auto it = mCharset.find(cp);
        if (it == mCharset.end()) continue;
        l.glyphs.push_back({it->second.first, pen, 0.0f});
        pen += it->second.second;
    }
    l.advancePx = pen;
    return l;
}

void LabelPlacer::setRoute(std::span<const glm::dvec2> route) {
    constexpr double kNearM = 25.0;
    mOnRoute.assign(mManifest.labels.size(), false);
    if (route.size() < 2) return;
    auto near = [&](glm::dvec2 p) {
        for (std::size_t i = 0; i + 1 < route.size(); ++i)
            if (planar::segmentDistance(p, route[i], route[i + 1]) <= kNearM) return true;
        return false;
    };
    for (std::size_t i = 0; i < mManifest.labels.size(); ++i) {
        const pack::Label &l = mManifest.labels[i];
        if (l.kind != pack::LabelKind::Road || l.pointsM.size() < 2) continue;
        std::size_t n = 0;
        for (const auto &q : l.pointsM)
            n += near(glm::dvec2(q[0], q[1]));
        mOnRoute[i] = 2 * n >= l.pointsM.size();
    }
}

void LabelPlacer::gather(const ProjectFn &project, int width, int height, const LabelOptions &o,
                         std::optional<double> timeS, std::span<const LandmarkState> landmarks,
                         std::span<const ContourLabelAnchor> contours) {
    Pending &pd = mPending;
    pd.frame = {};
    pd.start = std::chrono::steady_clock::now();
    pd.options = &o, pd.width = width, pd.height = height, pd.timeS = timeS;
    pd.slots.clear(), pd.dynamic.clear(), pd.ids.clear(), pd.priorities.clear(), pd.layouts.clear();
    pd.slotOf.clear(), pd.seen.clear(), pd.drawn.clear(), pd.next.clear();
    // Fades on the app's clock; without one, placed labels show at once.
    pd.dt = timeS && mLastTimeS ? float(std::max(0.0, *timeS - *mLastTimeS)) : 0.0f;
    mLastTimeS = timeS;
    pd.step = !timeS ? 1.0f : o.fadeSeconds > 0.0f ? pd.dt / o.fadeSeconds : 1.0f;
    const auto &labels = mManifest.labels;
    const pack::GlyphAtlas &atlas = mManifest.glyphs;
    if (width <= 0 || height <= 0) return;
    if (!o.enabled || labels.empty() || atlas.empty()) {
        mOpacity.clear(); // no labels: the attribution and the markers still show
        return;
    }
    const float dpr = std::max(o.devicePixelRatio, 0.1f);
    const float scale = o.sizePx * dpr / std::max(atlas.emPx, 1.0f);
    const float pad = o.paddingPx * dpr, repeat = std::max(o.repeatPx * dpr, 50.0f);
    const float maxTurn = o.maxTurnDeg * kPi / 180.0f;
    const float iconScale = o.iconSizePx * dpr / std::max(atlas.emPx, 1.0f);
    std::unordered_map<std::uint32_t, const LandmarkState *> enhanced;
    for (const LandmarkState &l : landmarks)
        enhanced[l.featureId] = &l;

    // Altitude labels on index contours, from the pack's digit template ("-0123456789 m").
    std::vector<pack::Label> &dynamic = pd.dynamic;
    std::vector<std::uint32_t> dynamicIds;
    for (const ContourLabelAnchor &c : contours) {
        pack::Label l;
        l.kind = pack::LabelKind::Contour;
        l.text = std::to_string(long(std::lround(c.valueM))) + " m";
        float pen = 0.0f;
        bool ok = !mDigits.empty();
        for (char ch : l.text) {
            auto it = mDigits.find(ch);
            if (it == mDigits.end()) {
                ok = false;
                break;
            }
            l.glyphs.push_back({it->second.first, pen, 0.0f});
            pen += it->second.second;
        }
        if (!ok) continue;
        l.advancePx = pen;
        l.pointsM = {{c.pointEnu.x, c.pointEnu.y, c.pointEnu.z}};
        dynamic.push_back(std::move(l));
        dynamicIds.push_back(0x80000000u | c.id);
    }
    // Slots: the pack's labels (not the template), then this frame's altitude labels; ids are
    // what fades remember them by.
    std::vector<const pack::Label *> &slots = pd.slots;
    std::vector<std::uint32_t> &ids = pd.ids;
    for (std::uint32_t i = 0; i < labels.size(); ++i)
        if (labels[i].kind != pack::LabelKind::Contour &&
            labels[i].kind != pack::LabelKind::Charset &&
            (o.pois || labels[i].kind != pack::LabelKind::Poi))
            slots.push_back(&labels[i]), ids.push_back(i);
    for (std::size_t k = 0; k < dynamic.size(); ++k)
        slots.push_back(&dynamic[k]), ids.push_back(dynamicIds[k]);

    // Every candidate's layouts this frame (a long road has several), by slot.
    std::vector<std::vector<Layout>> &layouts = pd.layouts;
    layouts.resize(slots.size());
    // The text is copied only where it is needed before output (altitudes crowd by value);
    // drawn layouts take theirs from the slot below.
    auto stamp = [&](Layout &out, std::size_t li) {
        out.id = ids[li], out.kind = slots[li]->kind;
        if (out.kind == pack::LabelKind::Contour) out.text = slots[li]->text;
    };
    Path path; // one for every road label: its memory is reused
    for (std::size_t li = 0; li < slots.size(); ++li) {
        const pack::Label &l = *slots[li];
        if (l.kind == pack::LabelKind::Road) {
            path.p.clear();
            for (const auto &q : l.pointsM) {
                glm::dvec2 px;
                if (!project(glm::dvec3(q[0], q[1], q[2]), px)) {
                    path.p.clear();
                    break;
                }
                if (!path.p.empty() && glm::distance(glm::vec2(px), path.p.back()) < 0.5f) continue;
                path.p.emplace_back(px);
            }
            if (path.p.size() < 2) continue;
            // A path wholly off the frame places nothing: skip its layout.
            glm::vec2 lo(1e30f), hi(-1e30f);
            for (const glm::vec2 &q : path.p)
                lo = glm::min(lo, q), hi = glm::max(hi, q);
            if (hi.x < 0.0f || hi.y < 0.0f || lo.x > float(width) || lo.y > float(height)) continue;
            path.s.assign(1, 0.0f);
            for (std::size_t i = 1; i < path.p.size(); ++i)
                path.s.push_back(path.s.back() + glm::distance(path.p[i], path.p[i - 1]));
            const float len = l.advancePx * scale;
            if (path.length() < len + 2.0f * pad) continue; // too short on screen
            const int copies = std::max(1, int(path.length() / repeat));
            for (int k = 0; k < copies; ++k) {
                const float centre = path.length() * (float(k) + 0.5f) / float(copies);
                const float a0 = centre - 0.5f * len, a1 = centre + 0.5f * len;
                // Upright: read left to right; else walk the path backwards.
                glm::vec2 pa, pb, t;
                path.at(a0, pa, t), path.at(a1, pb, t);
                const bool flip = pb.x < pa.x;
                Layout out;
                out.glyphs.reserve(l.glyphs.size()), out.boxes.reserve(l.glyphs.size());
                out.tight.reserve(l.glyphs.size()), out.tightAngles.reserve(l.glyphs.size());
                bool ok = true;
                for (const pack::LabelGlyph &g : l.glyphs) {
                    const pack::GlyphInfo &gi = atlas.glyphs[g.glyph];
                    const glm::vec2 bc = bitmapCentre(gi);
                    const float along = (g.xPx + bc.x) * scale;
                    const float a = flip ? a1 - along : a0 + along;
                    // The summed turn under this glyph's window stays below the limit.
                    const float half =
                        0.5f * std::max(float(gi.width) * scale, 0.5f * o.sizePx * dpr);
                    if (path.turn(a - half, a + half) > maxTurn) {
                        ok = false;
                        break;
                    }
                    glm::vec2 p, tan;
                    path.at(a, p, tan);
                    if (flip) tan = -tan;
                    // Up on screen is the tangent turned anticlockwise (y down). The text is
                    // centred on the road: baseline a third of an em below the centreline.
                    const glm::vec2 up(tan.y, -tan.x);
                    const float rise = (g.yPx + bc.y - 0.33f * atlas.emPx) * scale;
                    addGlyph(out, gi, p + up * rise, std::atan2(tan.y, tan.x), scale, g.glyph, pad);
                }
                stamp(out, li);
                if (ok && inFrame(out.bbox)) layouts[li].push_back(std::move(out));
            }
            continue;
        }
        // Point labels: landmarks above their (scaled, displaced) top.
        glm::dvec3 anchor(l.pointsM[0][0], l.pointsM[0][1], l.pointsM[0][2]);
        if (l.kind == pack::LabelKind::Landmark) {
            if (auto it = enhanced.find(l.featureId); it != enhanced.end()) {
                const LandmarkState &st = *it->second;
                anchor.x = st.centreEnu.x + st.offsetM.x, anchor.y = st.centreEnu.y + st.offsetM.y;
                // The top rises with the scale above the ground (the ground is z at scale 1
                // minus the height: the anchor holds ground + height).
                const auto f = std::lower_bound(
                    mManifest.features.begin(), mManifest.features.end(), l.featureId,
                    [](const pack::Feature &x, std::uint32_t v) { return x.id < v; });
                if (f != mManifest.features.end() && f->id == l.featureId)
                    anchor.z = (anchor.z - f->heightM) + f->heightM * st.scale;
            }
        }
        glm::dvec2 px;
        if (!project(anchor, px)) continue;
        Layout out;
        if (l.kind == pack::LabelKind::Poi) {
            const std::uint32_t poi = mPoiOfLabel[ids[li]];
            if (poi == kNoIndex) continue;
            // Thinned with distance: shown while the area it serves spans poiServedPx.
            glm::dvec2 edge;
            const double r = poiServedRadiusM(l.rank);
            if (!project(anchor + glm::dvec3(r, 0.0, 0.0), edge) ||
                glm::distance(edge, px) < o.poiServedPx * dpr)
                continue;
            layoutPoi(out, l, mManifest.pois[poi], atlas, glm::vec2(px), scale, iconScale, pad);
            out.poi = poi;
            stamp(out, li);
            if (inFrame(out.bbox)) layouts[li].push_back(std::move(out));
            continue;
        }
        const float lift = l.kind == pack::LabelKind::Landmark ? 0.9f * atlas.emPx * scale : 0.0f;
        const glm::vec2 origin(float(px.x) - 0.5f * l.advancePx * scale,
                               float(px.y) - lift + 0.33f * atlas.emPx * scale);
        for (const pack::LabelGlyph &g : l.glyphs) {
            const pack::GlyphInfo &gi = atlas.glyphs[g.glyph];
            const glm::vec2 bc = bitmapCentre(gi);
            addGlyph(out, gi, origin + glm::vec2((g.xPx + bc.x) * scale, -(g.yPx + bc.y) * scale),
                     0.0f, scale, g.glyph, pad);
        }
        stamp(out, li);
        if (inFrame(out.bbox)) layouts[li].push_back(std::move(out));
    }

    // Where each candidate stands in the priority order; where it was (fades at the edge).
    pd.priorities.resize(slots.size());
    for (std::uint32_t i = 0; i < slots.size(); ++i) {
        if (layouts[i].empty()) continue;
        pd.priorities[i] = priority(i);
        pd.seen[ids[i]] = layouts[i].front().bbox, pd.slotOf[ids[i]] = i;
    }
    pd.frame.candidates = pd.slotOf.size();
}

} // namespace loamap

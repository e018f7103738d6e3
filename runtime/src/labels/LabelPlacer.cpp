// SPDX-License-Identifier: MIT
#include "LabelPlacer.h"

#include <loamap/Planar.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace loamap {

namespace {

constexpr float kPi = 3.14159265358979f;

// Occupied boxes in a screen grid.
class CollisionGrid {
  public:
    CollisionGrid(int width, int height, float cellPx)
        : mCell(std::max(cellPx, 4.0f)), mW(int(std::ceil(float(width) / mCell)) + 1),
          mH(int(std::ceil(float(height) / mCell)) + 1), mCells(std::size_t(mW) * mH) {}
    bool free(const std::array<float, 4> &b) const {
        bool ok = true;
        visit(b, [&](const std::vector<std::array<float, 4>> &cell) {
            for (const auto &o : cell)
                ok = ok && (b[2] <= o[0] || b[0] >= o[2] || b[3] <= o[1] || b[1] >= o[3]);
        });
        return ok;
    }
    void insert(const std::array<float, 4> &b) {
        visit(b, [&](std::vector<std::array<float, 4>> &cell) { cell.push_back(b); });
    }

  private:
    template <typename Fn> void visit(const std::array<float, 4> &b, Fn &&fn) const {
        const_cast<CollisionGrid *>(this)->visitMut(b, fn);
    }
    template <typename Fn> void visitMut(const std::array<float, 4> &b, Fn &&fn) {
        const int x0 = std::clamp(int(b[0] / mCell), 0, mW - 1),
                  x1 = std::clamp(int(b[2] / mCell), 0, mW - 1);
        const int y0 = std::clamp(int(b[1] / mCell), 0, mH - 1),
                  y1 = std::clamp(int(b[3] / mCell), 0, mH - 1);
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x)
                fn(mCells[std::size_t(y) * mW + x]);
    }
    float mCell;
    int mW, mH;
    std::vector<std::vector<std::array<float, 4>>> mCells;
};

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

using Layout = LabelLayout;

void addGlyph(Layout &out, const pack::GlyphInfo &g, glm::vec2 centre, float angle, float scale,
              std::uint16_t index, float pad) {
    out.glyphs.push_back({centre, angle, scale, index, 1.0f});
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
glm::vec2 bitmapCentre(const pack::GlyphInfo &g) {
    return {float(g.left) + 0.5f * g.width, float(g.top) - 0.5f * g.height};
}

} // namespace

LabelPlacer::LabelPlacer(const pack::Manifest &m) : mManifest(m) {
    for (const pack::Label &l : m.labels) {
        if (l.kind != pack::LabelKind::Contour || l.glyphs.size() != l.text.size()) continue;
        for (std::size_t i = 0; i < l.glyphs.size(); ++i) {
            const float next = i + 1 < l.glyphs.size() ? l.glyphs[i + 1].xPx : l.advancePx;
            mDigits[l.text[i]] = {l.glyphs[i].glyph, next - l.glyphs[i].xPx};
        }
    }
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

LabelFrame LabelPlacer::place(const ProjectFn &project, int width, int height,
                              const LabelOptions &o, std::optional<double> timeS,
                              std::span<const LandmarkState> landmarks,
                              std::span<const ContourLabelAnchor> contours) {
    const auto t0 = std::chrono::steady_clock::now();
    LabelFrame frame;
    const auto &labels = mManifest.labels;
    const pack::GlyphAtlas &atlas = mManifest.glyphs;
    if (!o.enabled || labels.empty() || atlas.empty() || width <= 0 || height <= 0) {
        mOpacity.clear();
        return frame;
    }
    const float dpr = std::max(o.devicePixelRatio, 0.1f);
    const float scale = o.sizePx * dpr / std::max(atlas.emPx, 1.0f);
    const float pad = o.paddingPx * dpr, repeat = std::max(o.repeatPx * dpr, 50.0f);
    const float maxTurn = o.maxTurnDeg * kPi / 180.0f;
    std::unordered_map<std::uint32_t, const LandmarkState *> enhanced;
    for (const LandmarkState &l : landmarks)
        enhanced[l.featureId] = &l;

    // Altitude labels on index contours, from the pack's digit template ("-0123456789 m").
    std::vector<pack::Label> dynamic;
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
    std::vector<const pack::Label *> slots;
    std::vector<std::uint32_t> ids;
    for (std::uint32_t i = 0; i < labels.size(); ++i)
        if (labels[i].kind != pack::LabelKind::Contour)
            slots.push_back(&labels[i]), ids.push_back(i);
    for (std::size_t k = 0; k < dynamic.size(); ++k)
        slots.push_back(&dynamic[k]), ids.push_back(dynamicIds[k]);

    // Every candidate's layouts this frame (a long road has several), by slot.
    std::vector<std::vector<Layout>> layouts(slots.size());
    auto inFrame = [&](const std::array<float, 4> &b) {
        return b[0] >= 0.0f && b[1] >= 0.0f && b[2] <= float(width) && b[3] <= float(height);
    };
    auto stamp = [&](Layout &out, std::size_t li) {
        out.id = ids[li], out.kind = slots[li]->kind, out.text = slots[li]->text;
    };
    for (std::size_t li = 0; li < slots.size(); ++li) {
        const pack::Label &l = *slots[li];
        if (l.kind == pack::LabelKind::Road) {
            Path path;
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

    // Priority order: shown last frame, the route's streets, then kind (landmark, place, road,
    // water, altitude), rank, length.
    std::vector<std::uint32_t> order;
    for (std::uint32_t i = 0; i < slots.size(); ++i)
        if (!layouts[i].empty()) order.push_back(i);
    frame.candidates = order.size();
    auto kindRank = [](pack::LabelKind k) {
        switch (k) {
        case pack::LabelKind::Landmark:
            return 0;
        case pack::LabelKind::Place:
            return 1;
        case pack::LabelKind::Road:
            return 2;
        case pack::LabelKind::Water:
            return 3;
        case pack::LabelKind::Contour:
            return 4;
        }
        return 5;
    };
    std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
        const bool sa = mOpacity.count(ids[a]) > 0, sb = mOpacity.count(ids[b]) > 0;
        if (sa != sb) return sa;
        if (onRoute(ids[a]) != onRoute(ids[b])) return onRoute(ids[a]); // the route's streets
        const pack::Label &x = *slots[a], &y = *slots[b];
        if (kindRank(x.kind) != kindRank(y.kind)) return kindRank(x.kind) < kindRank(y.kind);
        if (x.rank != y.rank) return x.rank > y.rank;
        return x.advancePx > y.advancePx;
    });
    // Fades on the app's clock; without one, placed labels show at once.
    const float dt = timeS && mLastTimeS ? float(std::max(0.0, *timeS - *mLastTimeS)) : 0.0f;
    mLastTimeS = timeS;
    const float step = !timeS ? 1.0f : o.fadeSeconds > 0.0f ? dt / o.fadeSeconds : 1.0f;
    // A label moving towards the frame's edge starts fading out a fade's travel before it
    // would cross it, so it is gone, not cut, when it gets there.
    std::unordered_map<std::uint32_t, std::array<float, 4>> seen;
    std::unordered_map<std::uint32_t, std::uint32_t> slotOf;
    for (std::uint32_t i : order)
        seen[ids[i]] = layouts[i].front().bbox, slotOf[ids[i]] = i;
    auto leaving = [&](std::uint32_t i, const Layout &lay) {
        auto it = mSeen.find(ids[i]);
        if (!timeS || dt <= 0.0f || it == mSeen.end() || &lay != &layouts[i].front()) return false;
        const float k = o.fadeSeconds / dt;
        std::array<float, 4> ahead = lay.bbox;
        for (std::size_t c = 0; c < 4; ++c)
            ahead[c] += (lay.bbox[c] - it->second[c]) * k;
        return !inFrame(ahead);
    };
    CollisionGrid grid(width, height, o.gridPx * dpr);
    // What is drawn, in priority order: (id, layouts).
    std::vector<std::pair<std::uint32_t, std::vector<const Layout *>>> drawn;
    std::unordered_map<std::uint32_t, float> next;
    // Altitudes repeat along a contour: one of a value per repeat distance on screen.
    std::unordered_map<std::string, std::vector<glm::vec2>> altitudes;
    auto crowded = [&](const Layout &lay) {
        if (lay.kind != pack::LabelKind::Contour) return false;
        const glm::vec2 c(0.5f * (lay.bbox[0] + lay.bbox[2]), 0.5f * (lay.bbox[1] + lay.bbox[3]));
        for (const glm::vec2 &o2 : altitudes[lay.text])
            if (glm::distance(c, o2) < repeat) return true;
        altitudes[lay.text].push_back(c);
        return false;
    };
    for (std::uint32_t i : order) {
        std::vector<const Layout *> lays;
        for (const Layout &lay : layouts[i]) {
            if (leaving(i, lay)) continue;
            bool ok = true;
            for (const auto &b : lay.boxes)
                ok = ok && grid.free(b);
            if (!ok || crowded(lay)) continue;
            for (const auto &b : lay.boxes)
                grid.insert(b);
            lays.push_back(&lay);
        }
        if (lays.empty()) continue;
        auto it = mOpacity.find(ids[i]);
        next[ids[i]] = std::min(1.0f, (it != mOpacity.end() ? it->second : 0.0f) + step);
        drawn.emplace_back(ids[i], std::move(lays));
    }
    // Fading out: drawn where they are now (or, off their geometry this frame, where they were
    // last), over whatever is there, until transparent; never outside the frame.
    std::unordered_map<std::uint32_t, Layout> stale;
    for (const auto &[id, op] : mOpacity) {
        if (next.count(id) || !timeS) continue;
        const float v = op - step;
        if (v <= 0.0f) continue;
        const Layout *lay = nullptr;
        if (auto sl = slotOf.find(id); sl != slotOf.end())
            lay = &layouts[sl->second].front();
        else if (auto it = mLast.find(id); it != mLast.end())
            lay = &(stale[id] = it->second);
        if (!lay || !inFrame(lay->bbox)) continue;
        next[id] = v;
        drawn.push_back({id, {lay}});
    }
    mOpacity = std::move(next);
    std::unordered_map<std::uint32_t, Layout> last;
    for (const auto &[id, lays] : drawn) {
        const float op = mOpacity[id];
        if (op <= 0.0f) continue;
        last[id] = *lays.front();
        for (const Layout *lay : lays) {
            PlacedLabel pl;
            pl.label = id, pl.kind = lay->kind, pl.text = lay->text;
            pl.bboxPx = lay->bbox, pl.opacity = op;
            for (const PlacedGlyph &g : lay->glyphs) {
                PlacedGlyph d = g;
                d.opacity = op;
                frame.glyphs.push_back(d);
            }
            pl.glyphBoxesPx = lay->tight;
            pl.glyphAnglesRad = lay->tightAngles;
            frame.labels.push_back(std::move(pl));
        }
    }
    mLast = std::move(last);
    mSeen = std::move(seen);
    frame.placementMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return frame;
}

} // namespace loamap

// SPDX-License-Identifier: MIT
// The placement's second and third steps: every gathered candidate, of one pack or of
// several, in one priority order into one collision grid; then fades and the frame.
#include "LabelPlacer.h"

#include <algorithm>
#include <string_view>

namespace loamap {

using namespace labels;
using Layout = LabelLayout;

LabelFrame LabelPlacer::place(const ProjectFn &project, int width, int height,
                              const LabelOptions &o, std::optional<double> timeS,
                              std::span<const LandmarkState> landmarks,
                              std::span<const ContourLabelAnchor> contours,
                              const LabelExtras &extras) {
    gather(project, width, height, o, timeS, landmarks, contours);
    LabelPlacer *self = this;
    placeTogether({&self, 1}, project, extras);
    return finish();
}

LabelPlacer::Priority LabelPlacer::priority(std::uint32_t slot) const {
    // Prominent POIs (rank >= 128: stations, hospitals, sights) before street names, the
    // others after them.
    const pack::Label &l = *mPending.slots[slot];
    int kind = 7;
    switch (l.kind) {
    case pack::LabelKind::Landmark:
        kind = 0;
        break;
    case pack::LabelKind::Place:
        kind = 1;
        break;
    case pack::LabelKind::Poi:
        kind = l.rank >= 128 ? 2 : 4;
        break;
    case pack::LabelKind::Road:
        kind = 3;
        break;
    case pack::LabelKind::Water:
        kind = 5;
        break;
    case pack::LabelKind::Contour:
    case pack::LabelKind::Charset:
        kind = 6;
        break;
    }
    const std::uint32_t id = mPending.ids[slot];
    return {mOpacity.count(id) > 0, onRoute(id), kind, int(l.rank), l.advancePx};
}

bool LabelPlacer::leaving(std::uint32_t slot, const Layout &lay) const {
    const Pending &pd = mPending;
    const auto it = mSeen.find(pd.ids[slot]);
    if (!pd.timeS || pd.dt <= 0.0f || it == mSeen.end() || &lay != &pd.layouts[slot].front())
        return false;
    const float k = pd.options->fadeSeconds / pd.dt;
    std::array<float, 4> ahead = lay.bbox;
    for (std::size_t c = 0; c < 4; ++c)
        ahead[c] += (lay.bbox[c] - it->second[c]) * k;
    return !inFrame(ahead);
}

void LabelPlacer::placeTogether(std::span<LabelPlacer *const> placers,
                                const ProjectFn &firstProject, const LabelExtras &extras) {
    if (placers.empty()) return;
    LabelPlacer &first = *placers.front();
    const Pending &p0 = first.mPending;
    const int width = p0.width, height = p0.height;
    if (!p0.options || width <= 0 || height <= 0) return;
    const LabelOptions &o = *p0.options;
    const float dpr = std::max(o.devicePixelRatio, 0.1f);
    const float repeat = std::max(o.repeatPx * dpr, 50.0f);
    CollisionGrid &grid = first.mGrid;
    grid.reset(width, height, o.gridPx * dpr);
    first.placeFixed(first.mPending.frame, grid, firstProject, width, height, o, extras);

    // Priority order across the placers: shown last frame, the route's streets, then kind
    // (landmark, place, prominent POI, road, POI, water, altitude), rank, length; ties in
    // placer order.
    std::vector<std::pair<std::uint32_t, std::uint32_t>> order; // (placer, slot)
    for (std::uint32_t k = 0; k < placers.size(); ++k)
        for (std::uint32_t i = 0; i < placers[k]->mPending.layouts.size(); ++i)
            if (!placers[k]->mPending.layouts[i].empty()) order.emplace_back(k, i);
    auto at = [&](const std::pair<std::uint32_t, std::uint32_t> &c) -> const Priority & {
        return placers[c.first]->mPending.priorities[c.second];
    };
    std::stable_sort(order.begin(), order.end(), [&](const auto &a, const auto &b) {
        const Priority &x = at(a), &y = at(b);
        if (x.shown != y.shown) return x.shown;
        if (x.route != y.route) return x.route;
        if (x.kind != y.kind) return x.kind < y.kind;
        if (x.rank != y.rank) return x.rank > y.rank;
        return x.advancePx > y.advancePx;
    });

    // The POI density cap: drawn POI icons keep poiSpacingPx apart. A distance, not screen
    // cells: a slow pan moves no POI across a cell's edge into a rival's, so none blinks.
    const float poiSpacing = std::max(o.poiSpacingPx * dpr, 1.0f);
    CollisionGrid poiGrid(width, height, poiSpacing);
    auto poiRoom = [&](const Layout &lay) {
        const float cx = 0.5f * (lay.icon[0] + lay.icon[2]),
                    cy = 0.5f * (lay.icon[1] + lay.icon[3]);
        const float r = 0.5f * poiSpacing;
        const std::array<float, 4> disc{cx - r, cy - r, cx + r, cy + r};
        if (!poiGrid.free(disc)) return false;
        poiGrid.insert(disc);
        return true;
    };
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
    // A road crossing a cut is one label in each pack: a pack's name of it keeps the repeat
    // distance from another pack's, as the copies of one label keep it along the road.
    std::unordered_map<std::string_view, std::vector<std::pair<std::uint32_t, glm::vec2>>> roads;
    auto named = [&](std::uint32_t k, const pack::Label &l, const Layout &lay) {
        if (placers.size() < 2 || l.kind != pack::LabelKind::Road) return false;
        const glm::vec2 c(0.5f * (lay.bbox[0] + lay.bbox[2]), 0.5f * (lay.bbox[1] + lay.bbox[3]));
        for (const auto &[other, where] : roads[l.text])
            if (other != k && glm::distance(c, where) < repeat) return true;
        roads[l.text].emplace_back(k, c);
        return false;
    };
    for (const auto &[k, i] : order) {
        LabelPlacer &pl = *placers[k];
        Pending &pd = pl.mPending;
        std::vector<const Layout *> lays;
        for (const Layout &lay : pd.layouts[i]) {
            if (pl.leaving(i, lay)) continue;
            bool ok = true;
            for (const auto &b : lay.boxes)
                ok = ok && grid.free(b);
            if (!ok || crowded(lay) || named(k, *pd.slots[i], lay)) continue;
            if (lay.poi != kNoIndex && !poiRoom(lay)) continue;
            for (const auto &b : lay.boxes)
                grid.insert(b);
            lays.push_back(&lay);
        }
        if (lays.empty()) continue;
        const std::uint32_t id = pd.ids[i];
        auto it = pl.mOpacity.find(id);
        pd.next[id] = std::min(1.0f, (it != pl.mOpacity.end() ? it->second : 0.0f) + pd.step);
        pd.drawn.emplace_back(id, std::move(lays));
    }
}

LabelFrame LabelPlacer::finish() {
    Pending &pd = mPending;
    LabelFrame frame = std::move(pd.frame);
    pd.frame = {};
    if (pd.width <= 0 || pd.height <= 0) return frame;
    // Fading out: drawn where they are now (or, off their geometry this frame, where they were
    // last), over whatever is there, until transparent; never outside the frame.
    std::unordered_map<std::uint32_t, Layout> stale;
    for (const auto &[id, op] : mOpacity) {
        if (pd.next.count(id) || !pd.timeS) continue;
        const float v = op - pd.step;
        if (v <= 0.0f) continue;
        const Layout *lay = nullptr;
        if (auto sl = pd.slotOf.find(id); sl != pd.slotOf.end())
            lay = &pd.layouts[sl->second].front();
        else if (auto it = mLast.find(id); it != mLast.end())
            lay = &(stale[id] = it->second);
        if (!lay || !inFrame(lay->bbox)) continue;
        pd.next[id] = v;
        pd.drawn.push_back({id, {lay}});
    }
    mOpacity = std::move(pd.next);
    pd.next.clear();
    std::unordered_map<std::uint32_t, Layout> last;
    for (const auto &[id, lays] : pd.drawn) {
        const float op = mOpacity[id];
        if (op <= 0.0f) continue;
        const auto sl = pd.slotOf.find(id);
        const std::string &text =
            sl != pd.slotOf.end() ? pd.slots[sl->second]->text : lays.front()->text;
        Layout &kept = last[id] = *lays.front();
        kept.text = text; // a label fading out off its geometry keeps it
        for (const Layout *lay : lays) {
            PlacedLabel out;
            out.label = id, out.kind = lay->kind, out.text = text;
            out.bboxPx = lay->bbox, out.opacity = op;
            for (const PlacedGlyph &g : lay->glyphs) {
                PlacedGlyph d = g;
                d.opacity = op;
                frame.glyphs.push_back(d);
            }
            out.glyphBoxesPx = lay->tight;
            out.glyphAnglesRad = lay->tightAngles;
            out.poi = lay->poi, out.iconPx = lay->icon;
            frame.labels.push_back(std::move(out));
        }
    }
    pd.drawn.clear();
    mLast = std::move(last);
    mSeen = std::move(pd.seen);
    pd.seen.clear();
    frame.placementMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - pd.start)
            .count();
    return frame;
}

} // namespace loamap

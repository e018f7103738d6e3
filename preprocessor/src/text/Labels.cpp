// SPDX-License-Identifier: MIT
#include "Labels.h"

#include "io/DemReader.h"
#include "split/Split.h"
#include "text/Icons.h"

#include <loamap/pack/Streets.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <set>
#include <stdexcept>
#include <utility>

namespace loamap::prep {

namespace {

// Chains roads of the network end to end (walking some backwards) into as few runs as
// possible: junctions are shared nodes. Each run as roads (kLabelRoadReversed where walked
// backwards).
std::vector<std::vector<std::uint32_t>> chain(const pack::RoadNetwork &net,
                                              const std::vector<std::uint32_t> &roads) {
    std::vector<std::vector<std::uint32_t>> out;
    std::vector<bool> used(roads.size(), false);
    auto first = [&](std::uint32_t run) {
        const auto &n = net.roads[run & ~pack::kLabelRoadReversed].nodes;
        return (run & pack::kLabelRoadReversed) ? n.back() : n.front();
    };
    auto last = [&](std::uint32_t run) {
        const auto &n = net.roads[run & ~pack::kLabelRoadReversed].nodes;
        return (run & pack::kLabelRoadReversed) ? n.front() : n.back();
    };
    for (std::size_t s = 0; s < roads.size(); ++s) {
        if (used[s]) continue;
        used[s] = true;
        std::deque<std::uint32_t> c{roads[s]};
        for (bool grew = true; grew;) {
            grew = false;
            for (std::size_t k = 0; k < roads.size(); ++k) {
                if (used[k]) continue;
                const std::uint32_t fwd = roads[k], back = roads[k] | pack::kLabelRoadReversed;
                if (last(c.back()) == first(fwd))
                    c.push_back(fwd);
                else if (last(c.back()) == first(back))
                    c.push_back(back);
                else if (first(c.front()) == last(fwd))
                    c.push_front(fwd);
                else if (first(c.front()) == last(back))
                    c.push_front(back);
                else
                    continue;
                used[k] = true;
                grew = true;
            }
        }
        out.emplace_back(c.begin(), c.end());
    }
    return out;
}

float groundAt(const TerrainGrid *t, glm::dvec2 p) { return t ? t->sample(p.x, p.y) : 0.0f; }

// UTF-8 to codepoints (invalid bytes skipped).
std::vector<std::uint32_t> codepointsOf(const std::string &s) {
    std::vector<std::uint32_t> out;
    for (std::size_t i = 0; i < s.size();) {
        const auto c = std::uint8_t(s[i]);
        const std::size_t n = c < 0x80         ? 1
                              : (c >> 5) == 6  ? 2
                              : (c >> 4) == 14 ? 3
                              : (c >> 3) == 30 ? 4
                                               : 0;
        if (n == 0 || i + n > s.size()) {
            ++i;
            continue;
        }
        std::uint32_t cp = n == 1 ? c : c & (0x7Fu >> n);
        for (std::size_t k = 1; k < n; ++k)
            cp = cp << 6 | (std::uint8_t(s[i + k]) & 0x3Fu);
        out.push_back(cp);
        i += n;
    }
    return out;
}

} // namespace

Result<LabelSet> buildLabels(const SourceData &data, const std::vector<pack::Landmark> &landmarks,
                             const pack::RoadNetwork &network, const Settings &s,
                             const TerrainGrid *terrain, const Split &split) {
    auto shaper =
        Shaper::open(s.labelFont.empty() ? defaultLabelFont() : s.labelFont,
                     s.labelFallbackFont.empty() ? defaultFallbackFont() : s.labelFallbackFont);
    if (!shaper) return tl::unexpected(shaper.error());
    if (s.labels && !data.pois.empty())
        if (auto icons = shaper->addIconFont(s.iconFont.empty() ? defaultIconFont() : s.iconFont);
            !icons)
            return tl::unexpected(icons.error());
    LabelSet out;
    auto add = [&](pack::Label l, const std::string &text) {
        ShapedText t = shaper->shape(text);
        if (t.glyphs.empty()) return; // nothing drawable (all controls, or in no font)
        l.text = std::move(t.text);
        l.glyphs = std::move(t.glyphs);
        l.advancePx = t.advancePx;
        out.labels.push_back(std::move(l));
    };
    // Rank 0 shapes every label: it alone holds every road's name and line where the ranks
    // hold part of them (keepOwnLinework), and writes the labels. The others rasterize a share
    // of its glyphs: the same glyph list on every rank.
    if (split.rank() == 0 && s.labels) {
        // Streets: the roads of the network of one text, chained (footways too, which the
        // city does not draw: a named one is a street to a pedestrian); the class is the
        // highest of them. Stored as those roads (the pack makes the points from them).
        std::map<std::string, std::pair<int, std::vector<std::uint32_t>>> streets;
        for (std::size_t i = 0; i < network.roads.size(); ++i) {
            const pack::NetworkRoad &r = network.roads[i];
            const std::string &text = r.name.empty() ? r.ref : r.name;
            if (text.empty()) continue;
            auto &e = streets[text];
            e.first = std::max<int>(e.first, r.roadClass);
            e.second.push_back(std::uint32_t(i));
        }
        for (auto &[text, e] : streets)
            for (auto &runs : chain(network, e.second)) {
                pack::Label l;
                l.kind = pack::LabelKind::Road;
                l.rank = std::uint8_t(std::clamp(e.first, 0, 5));
                std::uint64_t any = ~std::uint64_t(0);
                if (!pack::streetPoints(network, runs, l.pointsM, any) || l.pointsM.size() < 2)
                    continue; // the points the pack's reader makes of the runs
                l.roadRuns = std::move(runs);
                add(std::move(l), text);
            }
        for (const pack::Landmark &lm : landmarks) {
            if (lm.name.empty()) continue;
            pack::Label l;
            l.kind = pack::LabelKind::Landmark;
            l.rank = std::uint8_t(std::min<std::uint32_t>(lm.level, 255));
            l.featureId = lm.featureId;
            const glm::dvec2 c(lm.centroidM[0], lm.centroidM[1]);
            l.pointsM.push_back({float(c.x), float(c.y), groundAt(terrain, c) + lm.heightM});
            add(std::move(l), lm.name);
        }
        for (const Place &p : data.places) {
            pack::Label l;
            l.kind = pack::LabelKind::Place;
            l.rank = p.rank;
            l.pointsM.push_back(
                {float(p.pointM.x), float(p.pointM.y), groundAt(terrain, p.pointM)});
            add(std::move(l), p.name);
        }
        std::map<pack::PoiCategory, std::optional<std::uint16_t>> icons;
        for (const PoiSource &p : data.pois) {
            auto [icon, fresh] = icons.try_emplace(p.category);
            if (fresh) {
                const IconCharacter c = iconOf(p.category);
                const ShapedText t = shaper->shapeGlyph(c.codepoint, c.iconFont);
                if (!t.glyphs.empty()) icon->second = t.glyphs.front().glyph;
            }
            if (!icon->second) continue;
            pack::Label l;
            l.kind = pack::LabelKind::Poi;
            l.rank = p.rank;
            l.pointsM.push_back(
                {float(p.pointM.x), float(p.pointM.y), groundAt(terrain, p.pointM)});
            const std::size_t before = out.labels.size();
            add(std::move(l), p.name);
            if (out.labels.size() == before) continue;
            out.pois.push_back(
                {std::uint32_t(before), p.osmId, p.osmType, p.category, *icon->second});
        }
        // Water: one label per name, at the centroid of its largest polygon.
        std::map<std::string, std::pair<double, glm::dvec2>> waters;
        for (const Area &a : data.areas) {
            if (a.cls != AreaClass::Water || a.name.empty()) continue;
            const double area = std::abs(signedArea(a.polygon.outer));
            auto [it, added] = waters.try_emplace(a.name, area, centroid(a.polygon));
            if (!added && area > it->second.first) it->second = {area, centroid(a.polygon)};
        }
        for (const auto &[name, w] : waters) {
            pack::Label l;
            l.kind = pack::LabelKind::Water;
            l.pointsM.push_back(
                {float(w.second.x), float(w.second.y), groundAt(terrain, w.second)});
            add(std::move(l), name);
        }
        // The template of altitude labels on index contours (the runtime composes "120 m" from
        // it): one glyph per character, so positions map back to characters.
        {
            const std::string digits = "-0123456789 m";
            ShapedText t = shaper->shape(digits);
            if (t.glyphs.size() == digits.size()) {
                pack::Label l;
                l.kind = pack::LabelKind::Contour;
                l.text = t.text;
                l.glyphs = std::move(t.glyphs);
                l.advancePx = t.advancePx;
                l.pointsM = {{0.0f, 0.0f, 0.0f}};
                out.labels.push_back(std::move(l));
            }
        }
    }
    // The characters text laid out at run time may use, each shaped alone: ASCII (not with
    // --labels off), the characters of the attribution, and the Latin-1 letters the names
    // already brought into the atlas (free). The rest of Latin-1 would add a glyph each to
    // every pack.
    if (split.rank() == 0) {
        std::set<std::uint32_t> wanted;
        for (std::uint32_t cp = 0x20; cp <= 0x7E && s.labels;
             ++cp) // --labels off: no markers' texts
            wanted.insert(cp);
        std::vector<std::string> notices = data.attribution;
        notices.insert(notices.end(), s.attribution.begin(), s.attribution.end());
        if (terrain) notices.push_back(terrain->attribution);
        notices.push_back("\u00A9\u00B7"); // the attribution line's own
        for (const std::string &n : notices)
            for (std::uint32_t cp : codepointsOf(n))
                wanted.insert(cp);
        for (std::uint32_t cp = 0xA0; cp <= 0xFF; ++cp)
            if (shaper->inAtlas(cp)) wanted.insert(cp);
        pack::Label l;
        l.kind = pack::LabelKind::Charset;
        float pen = 0.0f;
        for (std::uint32_t cp : wanted) {
            if (l.glyphs.size() >= pack::kMaxLabelGlyphs) break;
            ShapedText t = shaper->shapeGlyph(cp, false);
            if (t.glyphs.empty()) continue;
            l.text += t.text;
            l.glyphs.push_back({t.glyphs.front().glyph, pen, 0.0f});
            pen += t.advancePx;
        }
        l.advancePx = pen;
        l.pointsM = {{0.0f, 0.0f, 0.0f}};
        if (!l.glyphs.empty()) out.labels.push_back(std::move(l));
    }
    if (split.size() > 1) {
        const auto bytes = fromRank0(split, [&](wire::Writer &w) {
            for (const auto &[font, id] : shaper->glyphList())
                w.pod(std::int32_t(font)), w.pod(std::uint32_t(id));
        });
        if (split.rank() != 0) {
            std::vector<std::pair<int, unsigned>> glyphs;
            wire::Reader rd(bytes);
            while (rd.ok() && !rd.done()) {
                std::int32_t font = 0;
                std::uint32_t id = 0;
                if (!rd.pod(font) || !rd.pod(id) || font < 0 || font > 2)
                    throw std::runtime_error("rank 0 sent a glyph list that does not decode");
                glyphs.emplace_back(int(font), unsigned(id));
            }
            shaper->useGlyphs(glyphs);
        }
    }
    out.atlas = shaper->atlas(split, resolveThreads(s.threads));
    out.stats = shaper->stats();
    return out;
}

} // namespace loamap::prep

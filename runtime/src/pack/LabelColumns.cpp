// SPDX-License-Identifier: MIT
#include "LabelColumns.h"

#include <loamap/pack/Streets.h>
#include <loamap/pack/Varint.h>

#include <cmath>

namespace loamap::pack {

namespace {

constexpr double kSub = 16.0; // glyph positions in 1/16 px
constexpr std::int64_t kMaxCoordinate = std::int64_t(1) << 40;

std::int64_t q(double v, double unit) { return std::llround(v / unit); }
bool within(std::int64_t v, std::int64_t limit) { return v > -limit && v < limit; }

} // namespace

std::vector<std::uint8_t> encodeLabels(const std::vector<Label> &labels) {
    VarintWriter w;
    for (const Label &l : labels) {
        w.u8(std::uint8_t(l.kind));
        w.u8(l.rank);
        w.v(l.featureId == kNoLabelFeature ? 0 : std::uint64_t(l.featureId) + 1);
        const std::size_t n = std::min<std::size_t>(l.text.size(), kMaxLabelText);
        w.v(n);
        for (std::size_t i = 0; i < n; ++i)
            w.u8(std::uint8_t(l.text[i]));
        w.v(l.glyphs.size());
        std::int64_t x = 0;
        for (const LabelGlyph &g : l.glyphs) {
            w.v(g.glyph);
            const std::int64_t gx = q(g.xPx, 1.0 / kSub);
            w.z(gx - x);
            x = gx;
            w.z(q(g.yPx, 1.0 / kSub));
        }
        w.v(std::uint64_t(std::max<std::int64_t>(0, q(l.advancePx, 1.0 / kSub))));
        if (!l.roadRuns.empty()) { // the network's roads: no points of its own
            w.v(0);
            w.v(l.roadRuns.size());
            std::int64_t road = 0;
            for (std::uint32_t run : l.roadRuns) {
                const std::int64_t k = run & ~kLabelRoadReversed;
                w.v(zigzag(k - road) << 1 | ((run & kLabelRoadReversed) ? 1 : 0));
                road = k;
            }
            continue;
        }
        w.v(l.pointsM.size());
        std::int64_t p[3] = {0, 0, 0};
        for (const auto &pt : l.pointsM)
            for (int k = 0; k < 3; ++k) {
                const std::int64_t v = q(pt[std::size_t(k)], kLabelQuantumM);
                w.z(v - p[k]);
                p[k] = v;
            }
    }
    return std::move(w.bytes());
}

std::vector<std::uint8_t> encodeGlyphAtlas(const GlyphAtlas &a) {
    VarintWriter w;
    w.v(a.width), w.v(a.height);
    w.v(std::uint64_t(std::llround(a.emPx * kSub))),
        w.v(std::uint64_t(std::llround(a.spreadPx * kSub)));
    for (const GlyphInfo &g : a.glyphs) {
        w.v(g.x), w.v(g.y), w.v(g.width), w.v(g.height);
        w.z(g.left), w.z(g.top);
    }
    // Six bits a pixel (a 64th of the spread is far below what a label's edge shows), as the
    // change from the pixel to the left: a distance field is smooth, so these compress well.
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        const std::uint32_t q = atlasLevel(a.pixels[i]);
        const std::uint32_t left = i % a.width == 0 ? 0 : atlasLevel(a.pixels[i - 1]);
        w.u8(std::uint8_t((q - left) & (kAtlasLevels - 1)));
    }
    return std::move(w.bytes());
}

Result<std::vector<Label>> decodeLabels(std::span<const std::uint8_t> payload, std::uint32_t count,
                                        std::size_t glyphCount, const RoadNetwork &network) {
    auto bad = [](const std::string &what) -> Result<std::vector<Label>> {
        return fail(ErrorCode::BadFormat, "labels: " + what);
    };
    VarintReader r(payload);
    // Each label takes eight bytes at least.
    if (count > kMaxLabels || count > r.remaining() / 8) return bad("label count is invalid");
    std::vector<Label> out(count);
    // The streets' points: each road of the network once in a label, twice at most.
    std::uint64_t budget = 1u << 16;
    for (const NetworkRoad &road : network.roads)
        budget += 2 * road.nodes.size();
    for (Label &l : out) {
        const std::uint8_t kind = r.u8();
        if (kind >= kLabelKindCount) return bad("unknown label kind");
        l.kind = LabelKind(kind);
        l.rank = r.u8();
        const std::uint64_t f = r.v();
        if (f > 0xFFFFFFFFull) return bad("feature id out of range");
        l.featureId = f == 0 ? kNoLabelFeature : std::uint32_t(f - 1);
        const std::uint64_t n = r.v();
        if (r.failed() || n > kMaxLabelText || n > r.remaining()) return bad("text is invalid");
        l.text.resize(std::size_t(n));
        for (char &c : l.text)
            c = char(r.u8());
        const std::uint64_t glyphs = r.v();
        if (r.failed() || glyphs > kMaxLabelGlyphs || glyphs > r.remaining() / 3)
            return bad("glyph count is invalid");
        l.glyphs.resize(std::size_t(glyphs));
        std::int64_t x = 0;
        for (LabelGlyph &g : l.glyphs) {
            const std::uint64_t index = r.v();
            const std::int64_t dx = r.z(), y = r.z();
            if (r.failed() || index >= glyphCount) return bad("glyph index out of range");
            if (!within(dx, 1 << 24) || !within(y, 1 << 24))
                return bad("glyph position out of range");
            x += dx;
            if (!within(x, 1 << 24)) return bad("glyph position out of range");
            g.glyph = std::uint16_t(index);
            g.xPx = float(double(x) / kSub), g.yPx = float(double(y) / kSub);
        }
        const std::uint64_t advance = r.v();
        if (advance > (1u << 24)) return bad("advance out of range");
        l.advancePx = float(double(advance) / kSub);
        const std::uint64_t points = r.v();
        if (points == 0 && !r.failed()) { // a street made of the network's roads
            const std::uint64_t runs = r.v();
            if (r.failed() || runs < 1 || runs > r.remaining() || runs > network.roads.size())
                return bad("road run count is invalid");
            std::int64_t road = 0;
            for (std::uint64_t i = 0; i < runs; ++i) {
                const std::uint64_t v = r.v();
                const std::int64_t d = unzigzag(v >> 1);
                if (!within(d, std::int64_t(kMaxRoads) + 1)) return bad("road run out of range");
                road += d;
                if (road < 0 || std::uint64_t(road) >= network.roads.size())
                    return bad("road run out of range");
                l.roadRuns.push_back(std::uint32_t(road) | ((v & 1) ? kLabelRoadReversed : 0));
            }
            if (r.failed()) return bad("section ends inside a label");
            if (!streetPoints(network, l.roadRuns, l.pointsM, budget) || l.pointsM.size() < 2)
                return bad("road runs make no centreline");
            continue;
        }
        if (r.failed() || points < 1 || points > kMaxLabelPoints || points > r.remaining() / 3)
            return bad("point count is invalid");
        l.pointsM.resize(std::size_t(points));
        std::int64_t p[3] = {0, 0, 0};
        for (auto &pt : l.pointsM)
            for (int k = 0; k < 3; ++k) {
                const std::int64_t d = r.z();
                if (!within(d, 2 * kMaxCoordinate)) return bad("point out of range");
                p[k] += d;
                if (!within(p[k], kMaxCoordinate)) return bad("point out of range");
                pt[std::size_t(k)] = float(double(p[k]) * kLabelQuantumM);
            }
        if (r.failed()) return bad("section ends inside a label");
    }
    if (r.remaining() != 0) return bad("trailing bytes");
    return out;
}

Result<GlyphAtlas> decodeGlyphAtlas(std::span<const std::uint8_t> payload, std::uint32_t count) {
    auto bad = [](const std::string &what) -> Result<GlyphAtlas> {
        return fail(ErrorCode::BadFormat, "glyph atlas: " + what);
    };
    VarintReader r(payload);
    GlyphAtlas a;
    const std::uint64_t w = r.v(), h = r.v(), em = r.v(), spread = r.v();
    if (r.failed() || w == 0 || h == 0 || w > kMaxAtlasSide || h > kMaxAtlasSide)
        return bad("size is invalid");
    if (em == 0 || em > 1024 * kSub || spread > 256 * kSub)
        return bad("em size or spread is invalid");
    if (count > kMaxAtlasGlyphs || count > r.remaining() / 6) return bad("glyph count is invalid");
    a.width = std::uint32_t(w), a.height = std::uint32_t(h);
    a.emPx = float(double(em) / kSub), a.spreadPx = float(double(spread) / kSub);
    a.glyphs.resize(count);
    for (GlyphInfo &g : a.glyphs) {
        const std::uint64_t x = r.v(), y = r.v(), gw = r.v(), gh = r.v();
        const std::int64_t left = r.z(), top = r.z();
        if (r.failed() || x + gw > w || y + gh > h) return bad("glyph rectangle outside the atlas");
        if (!within(left, 1 << 14) || !within(top, 1 << 14))
            return bad("glyph bearing out of range");
        g = {std::uint16_t(x),  std::uint16_t(y),   std::uint16_t(gw),
             std::uint16_t(gh), std::int16_t(left), std::int16_t(top)};
    }
    if (r.remaining() != w * h) return bad("pixels missing or trailing");
    a.pixels.resize(std::size_t(w * h));
    std::uint32_t q = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        q = ((i % w == 0 ? 0 : q) + r.u8()) & (kAtlasLevels - 1);
        a.pixels[i] = atlasValue(q);
    }
    return a;
}

} // namespace loamap::pack

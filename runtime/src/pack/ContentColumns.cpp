// SPDX-License-Identifier: MIT
#include "ContentColumns.h"

#include <loamap/pack/Varint.h>

namespace loamap::pack {

std::vector<std::uint8_t> encodePois(const std::vector<Poi> &pois) {
    VarintWriter w;
    std::uint32_t label = 0;
    std::int64_t osm = 0;
    for (const Poi &p : pois) {
        w.v(p.label - label), label = p.label;
        w.z(p.osmId - osm), osm = p.osmId;
        w.u8(std::uint8_t(p.osmType));
        w.u8(std::uint8_t(p.category));
        w.v(p.iconGlyph);
    }
    return std::move(w.bytes());
}

std::vector<std::uint8_t> encodeAttribution(const std::vector<Notice> &notices) {
    VarintWriter w;
    for (const Notice &notice : notices) {
        const std::string &s = notice.text;
        const std::size_t n = std::min<std::size_t>(s.size(), kMaxAttributionText);
        w.u8(notice.onMap ? kNoticeOnMap : 0);
        w.v(n);
        for (std::size_t i = 0; i < n; ++i)
            w.u8(std::uint8_t(s[i]));
    }
    return std::move(w.bytes());
}

Result<std::vector<Poi>> decodePois(std::span<const std::uint8_t> payload, std::uint32_t count,
                                    const std::vector<Label> &labels, std::size_t glyphCount) {
    auto bad = [](const std::string &what) -> Result<std::vector<Poi>> {
        return fail(ErrorCode::BadFormat, "points of interest: " + what);
    };
    VarintReader r(payload);
    // Each POI takes five bytes at least.
    if (count > kMaxPois || count > r.remaining() / 5) return bad("POI count is invalid");
    std::vector<Poi> out(count);
    std::uint64_t label = 0;
    std::int64_t osm = 0;
    for (std::size_t i = 0; i < out.size(); ++i) {
        Poi &p = out[i];
        const std::uint64_t dl = r.v();
        const std::int64_t dosm = r.z();
        const std::uint8_t type = r.u8(), category = r.u8();
        const std::uint64_t icon = r.v();
        if (r.failed()) return bad("section ends inside a POI");
        if ((i > 0 && dl == 0) || dl >= labels.size() || label + dl >= labels.size())
            return bad("a POI's label is out of range");
        label += dl;
        if (labels[std::size_t(label)].kind != LabelKind::Poi)
            return bad("a POI's label is not a POI name");
        if (dosm <= -(std::int64_t(1) << 62) || dosm >= (std::int64_t(1) << 62))
            return bad("OSM id out of range");
        osm += dosm;
        if (type > std::uint8_t(OsmType::Relation)) return bad("unknown OSM type");
        if (category >= kPoiCategoryCount) return bad("unknown category");
        if (icon >= glyphCount) return bad("icon glyph out of range");
        p.label = std::uint32_t(label), p.osmId = osm, p.osmType = OsmType(type);
        p.category = PoiCategory(category), p.iconGlyph = std::uint16_t(icon);
    }
    if (r.remaining() != 0) return bad("trailing bytes");
    return out;
}

Result<std::vector<Notice>> decodeAttribution(std::span<const std::uint8_t> payload,
                                              std::uint32_t count) {
    auto bad = [](const std::string &what) -> Result<std::vector<Notice>> {
        return fail(ErrorCode::BadFormat, "attribution: " + what);
    };
    VarintReader r(payload);
    if (count > kMaxAttributionStrings || count > r.remaining() / 3)
        return bad("notice count is invalid");
    std::vector<Notice> out(count);
    for (Notice &notice : out) {
        const std::uint8_t flags = r.u8();
        if (flags & ~kNoticeOnMap) return bad("unknown notice flags");
        notice.onMap = (flags & kNoticeOnMap) != 0;
        std::string &s = notice.text;
        const std::uint64_t n = r.v();
        if (r.failed() || n == 0 || n > kMaxAttributionText || n > r.remaining())
            return bad("a notice's length is invalid");
        s.resize(std::size_t(n));
        for (char &c : s)
            c = char(r.u8());
    }
    if (r.remaining() != 0) return bad("trailing bytes");
    return out;
}

} // namespace loamap::pack

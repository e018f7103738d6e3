// SPDX-License-Identifier: MIT
// The app's content on the map and its questions: markers, hits, feature and POI records,
// rectangle queries, attribution (MapRenderer, loamap/MapContent.h).
#include "render/MapRendererImpl.h"

#include <loamap/Geodesy.h>
#include <loamap/Names.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace loamap {

namespace {

bool inside(const std::array<float, 4> &b, double x, double y) {
    return x >= b[0] && x <= b[2] && y >= b[1] && y <= b[3];
}

} // namespace

Result<void> MapRenderer::setMarker(const Marker &m) {
    Impl &d = *mImpl;
    auto bad = [](const std::string &what) -> Result<void> {
        return fail(ErrorCode::InvalidArgument, "marker: " + what);
    };
    if (m.id > kMaxMarkerId) return bad("id above 2^30 - 1");
    if (m.width < 0 || m.height < 0 || m.width > kMaxMarkerSidePx || m.height > kMaxMarkerSidePx)
        return bad("image larger than " + std::to_string(kMaxMarkerSidePx) + " px a side");
    if (m.rgba.size() != std::size_t(m.width) * std::size_t(m.height) * 4)
        return bad("image bytes are not width x height x 4");
    if (!(m.anchor.x >= 0.0f && m.anchor.x <= 1.0f && m.anchor.y >= 0.0f && m.anchor.y <= 1.0f))
        return bad("anchor outside 0..1");
    const auto &b = d.pack->manifest().origin.boundsM;
    constexpr double kOutsideM = 1000.0;
    if (!std::isfinite(m.positionM.x) || !std::isfinite(m.positionM.y) ||
        m.positionM.x < b[0] - kOutsideM || m.positionM.x > b[2] + kOutsideM ||
        m.positionM.y < b[1] - kOutsideM || m.positionM.y > b[3] + kOutsideM)
        return bad("position not finite or more than 1 km outside the pack");
    if (m.text.size() > pack::kMaxLabelText) return bad("text longer than 1024 bytes");
    auto it = std::find_if(d.markers.begin(), d.markers.end(),
                           [&](const Marker &x) { return x.id == m.id; });
    if (it == d.markers.end()) {
        if (d.markers.size() >= kMaxMarkers) return bad("too many markers");
        d.markers.push_back(m);
    } else {
        *it = m;
    }
    ++d.markersVersion;
    d.labels->setMarkers(d.markers);
    d.dirty = true;
    return {};
}

bool MapRenderer::removeMarker(std::uint32_t id) {
    Impl &d = *mImpl;
    auto it = std::find_if(d.markers.begin(), d.markers.end(),
                           [&](const Marker &x) { return x.id == id; });
    if (it == d.markers.end()) return false;
    d.markers.erase(it);
    ++d.markersVersion;
    d.labels->setMarkers(d.markers);
    d.dirty = true;
    return true;
}

const std::vector<Marker> &MapRenderer::markers() const noexcept { return mImpl->markers; }

const std::vector<pack::Notice> &MapRenderer::attribution() const noexcept {
    return mImpl->layers.empty() ? mImpl->pack->manifest().attribution : mImpl->notices;
}

Hit MapRenderer::hit(int x, int y, int width, int height) {
    if (x < 0 || y < 0 || x >= width || y >= height) return {};
    const double px = x + 0.5, py = y + 0.5;
    // The last frame's overlay, topmost first: markers (drawn before the labels but kept clear
    // of them), then POIs by icon or name.
    const LabelFrame &f = mImpl->labels->frame();
    for (const PlacedLabel &l : f.labels)
        if (l.marker != kNoIndex && inside(l.iconPx, px, py)) return {HitKind::Marker, l.marker};
    for (std::uint32_t k = 0; k <= mImpl->layers.size(); ++k) { // every pack's POIs
        const LabelFrame &lf = k == 0 ? f : mImpl->layers[k - 1].map->mImpl->labels->frame();
        for (const PlacedLabel &l : lf.labels) {
            if (l.poi == kNoIndex) continue;
            bool on = inside(l.iconPx, px, py);
            for (const auto &g : l.glyphBoxesPx)
                on = on || inside(g, px, py);
            if (on) return {HitKind::Poi, l.poi, k};
        }
    }
    const std::uint32_t id = pick(x, y, width, height);
    if (id == kPickLocation) return {HitKind::Location, 0};
    if (id == 0) return {};
    return {HitKind::Feature, id, mImpl->pickedPack};
}

std::vector<std::uint32_t> MapRenderer::queryRect(int x0, int y0, int x1, int y1, int width,
                                                  int height, std::uint32_t pack) {
    x0 = std::clamp(x0, 0, width), x1 = std::clamp(x1, 0, width);
    y0 = std::clamp(y0, 0, height), y1 = std::clamp(y1, 0, height);
    if (x0 >= x1 || y0 >= y1 || mImpl->contextLost) return {};
    mImpl->renderIdPass(width, height);
    const std::vector<std::uint8_t> rgba = mImpl->idPass.readAll();
    std::set<std::uint32_t> ids;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x)
            if (const std::uint8_t *px =
                    rgba.data() + (std::size_t(y) * std::size_t(width) + x) * 4;
                decodePack(px) == pack)
                if (const std::uint32_t id = decodeId(px)) ids.insert(id);
    return {ids.begin(), ids.end()};
}

std::optional<FeatureInfo> MapRenderer::featureInfo(std::uint32_t id, std::uint32_t pack) const {
    if (pack > 0) { // another pack's, its footprint carried into this pack's frame
        if (pack > mImpl->layers.size()) return std::nullopt;
        const MapRenderer &l = *mImpl->layers[pack - 1].map;
        std::optional<FeatureInfo> f = l.featureInfo(id);
        if (f) f->boundsM = mImpl->boundsFromLayer(l.manifest(), f->boundsM);
        return f;
    }
    const pack::Manifest &m = mImpl->pack->manifest();
    const pack::Feature *f = pack::findFeature(m, id);
    if (!f) return std::nullopt;
    FeatureInfo out;
    out.id = f->id;
    out.kind = std::string(featureKindName(*f));
    out.name = f->name, out.osmId = f->osmId;
    if (f->source == pack::kFeatureSourceCityJson)
        out.sourceId = "cityjson";
    else if (f->source == pack::kFeatureSourceOsmNode)
        out.sourceId = "osm:node/" + std::to_string(f->osmId);
    else if (f->osmId != 0)
        out.sourceId =
            (f->osmId > 0 ? "osm:way/" : "osm:relation/") + std::to_string(std::llabs(f->osmId));
    out.heightM = f->heightM, out.baseM = f->baseM;
    out.loa = f->loa, out.lastLoa = f->lastLoa;
    if (f->landmarkIndex != pack::kNoLandmark && f->landmarkIndex < m.landmarks.size()) {
        const pack::Landmark &l = m.landmarks[f->landmarkIndex];
        out.landmarkLevel = int(l.level);
        if (out.name.empty()) out.name = l.name;
        if (out.osmId == 0) out.osmId = l.osmId;
    }
    const auto &b = f->boundsM;
    out.boundsM = {b[0], b[1], b[2], b[3]};
    const glm::dvec3 g =
        enuToGeodetic(m.origin.latDeg, m.origin.lonDeg, m.origin.heightM,
                      {0.5 * (double(b[0]) + b[2]), 0.5 * (double(b[1]) + b[3]), 0.0});
    out.latDeg = g.x, out.lonDeg = g.y;
    return out;
}

std::optional<PoiInfo> MapRenderer::poiInfo(std::uint32_t index, std::uint32_t pack) const {
    if (pack > 0) { // another pack's, its point carried into this pack's frame
        if (pack > mImpl->layers.size()) return std::nullopt;
        const MapRenderer &l = *mImpl->layers[pack - 1].map;
        std::optional<PoiInfo> p = l.poiInfo(index);
        if (p) p->pointM = mImpl->fromLayer(l.manifest(), p->pointM);
        return p;
    }
    const pack::Manifest &m = mImpl->pack->manifest();
    if (index >= m.pois.size()) return std::nullopt;
    static constexpr const char *kTypes[] = {"node", "way", "relation"};
    const pack::Poi &p = m.pois[index];
    const pack::Label &l = m.labels[p.label];
    PoiInfo out;
    out.index = index;
    out.category = std::string(pack::poiCategoryName(p.category));
    out.name = l.text, out.osmId = p.osmId, out.osmType = kTypes[std::size_t(p.osmType)];
    out.rank = l.rank;
    out.pointM = {l.pointsM[0][0], l.pointsM[0][1], l.pointsM[0][2]};
    const glm::dvec3 g = enuToGeodetic(m.origin.latDeg, m.origin.lonDeg, m.origin.heightM,
                                       {out.pointM.x, out.pointM.y, 0.0});
    out.latDeg = g.x, out.lonDeg = g.y;
    return out;
}

} // namespace loamap

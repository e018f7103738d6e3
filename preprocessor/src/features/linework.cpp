// SPDX-License-Identifier: MIT
// The versions of roads and areas per LOA (pieces.h): ribbons and flat or fuzzy areas,
// simplified to each LOA's tolerance, a new version only where it saves vertices.
#include "features/pieces.h"
#include "features/versions.h"
#include "generalize/loascale.h"
#include "geom/clip.h"
#include "split/SceneWire.h"

#include <loamap/pack/RoadRibbon.h>

#include <algorithm>
#include <limits>

namespace loamap::prep {

void write(wire::Writer &w, const std::vector<Piece> &pieces) {
    w.pod(std::uint64_t(pieces.size()));
    for (const Piece &p : pieces) {
        w.pod(p.boundsM), w.pod(p.first), w.pod(p.last), w.pod(p.flags);
        w.pod(std::uint8_t(p.fuzzy));
        // The geometry stays with its maker, which encodes or sends it at the tile stage.
        wire::writeSummary(w, p.mesh);
        w.pod(std::uint8_t(p.casingIfAny() != nullptr));
        if (p.casingIfAny()) wire::writeSummary(w, *p.casingIfAny());
    }
}
bool read(wire::Reader &r, std::vector<Piece> &pieces) {
    std::uint64_t n = 0;
    if (!r.pod(n) || n > (1u << 20)) return false;
    pieces.resize(n);
    for (Piece &p : pieces) {
        std::uint8_t fuzzy = 0, casing = 0;
        if (!r.pod(p.boundsM) || !r.pod(p.first) || !r.pod(p.last) || !r.pod(p.flags) ||
            !r.pod(fuzzy) || !wire::readSummary(r, p.mesh, 0) || !r.pod(casing) ||
            (casing && !wire::readSummary(r, p.casing(), 0)))
            return false;
        p.fuzzy = fuzzy != 0;
    }
    return true;
}

namespace {

// A version's piece before its geometry: bounds, version flags, LOA span.
Piece pieceOf(const std::vector<Version> &versions, const Version &v) {
    Piece p;
    p.boundsM = unionBounds(v.shape);
    p.flags = versionFlags(versions, v);
    p.first = std::uint8_t(v.first), p.last = std::uint8_t(v.last);
    p.fuzzy = v.fuzzy;
    return p;
}

} // namespace

namespace {

// Higher classes draw a little higher, so junctions show the major road on top. The steps are
// wide enough for a 24-bit depth buffer at city distances (0.06 m resolution at 1 km with the
// camera's near plane at distance/1000).
float roadHeight(const Road &r) { return 0.35f + 0.06f * float(r.styleClass); }

// The bounds of the fill, and the fill's reaching as far as the casing it derives.
void finishFill(Piece &p) {
    finishBounds(p.mesh);
    p.boundsM = {p.mesh.boundsM[0], p.mesh.boundsM[1], p.mesh.boundsM[3], p.mesh.boundsM[4]};
    for (int a = 0; a < 2; ++a)
        p.mesh.boundsM[a] -= pack::kPrismOutlineWidthM,
            p.mesh.boundsM[a + 3] += pack::kPrismOutlineWidthM;
}

// A road near the pack's edge: its ribbon as an outline clipped to the extent.
std::vector<Piece> clippedRoadPieces(const Road &r, const Generalization &g, const SourceData &data,
                                     const Settings &s, double w, std::size_t last) {
    std::vector<Version> versions;
    for (std::size_t k = 0; k <= last; ++k) {
        const double tol = toleranceOf(g.scale, k, s);
        auto fill = clipToSurface(clip::bufferLines({simplifyLine(r.line, tol)}, {w}, tol), data);
        if (fill.empty()) break;
        addVersion(versions, k, std::move(fill));
    }
    std::vector<Piece> out;
    for (const Version &v : versions) {
        Piece p = pieceOf(versions, v);
        for (const Polygon &poly : v.shape)
            flat(p.mesh, poly, roadHeight(r));
        for (PrismPart &part : p.mesh.geo().prisms)
            part.outlined = true;
        finishFill(p);
        const double tol = toleranceOf(g.scale, v.first, s);
        for (const Polygon &poly :
             clipToSurface(clip::bufferLines({simplifyLine(r.line, tol)}, {w + 1.0}, tol), data))
            flat(p.casing(), poly, roadHeight(r) - pack::kPrismOutlineDropM);
        finishBounds(p.casing());
        out.push_back(std::move(p));
    }
    return out;
}

} // namespace

// Roads: centre lines slightly above the ground, widened by the decoder (pack::roadRibbon), on
// the LOAs whose cells they bound; simplified and joins rounded to each LOA's tolerance, a new
// version only where that saves points. A road whose casing would reach past the pack's extent
// is stored as its ribbon's outline clipped to the extent instead.
std::vector<Piece> roadPieces(const Road &r, const Generalization &g, const SourceData &data,
                              const Settings &s, std::size_t loaCount) {
    const double w = s.halfWidthM[std::min<std::size_t>(r.styleClass, s.halfWidthM.size() - 1)];
    std::size_t last = 0;
    for (std::size_t loa = 1; loa < loaCount; ++loa)
        if (r.weight >= g.cellLoas[loa - 1].minWeight) last = loa;
    const double reach = w + pack::kPrismOutlineWidthM + 0.1;
    const auto &box = data.boundsM;
    for (const glm::dvec2 &p : r.line)
        if (p.x - reach < box[0] || p.y - reach < box[1] || p.x + reach > box[2] ||
            p.y + reach > box[3])
            return clippedRoadPieces(r, g, data, s, w, last);
    // What a version costs to draw: its ribbon's triangles at that LOA's tolerance.
    const auto triangles = [&](const std::vector<CutLine> &lines, std::size_t k) {
        pack::RibbonMesh mesh;
        std::vector<glm::vec2> pts;
        for (const CutLine &l : lines) {
            pts.assign(l.points.begin(), l.points.end());
            pack::roadRibbon(pts, float(w), float(toleranceOf(g.scale, k, s)), !l.cutStart,
                             !l.cutEnd, mesh);
        }
        return double(mesh.indices.size() / 3);
    };
    std::vector<Version> versions;
    for (std::size_t k = 0; k <= last; ++k) {
        CutLine line{simplifyLine(r.line, toleranceOf(g.scale, k, s))};
        if (std::all_of(line.points.begin(), line.points.end(),
                        [&](glm::dvec2 p) { return p == line.points.front(); }))
            break;
        addVersion(versions, k, std::vector<CutLine>{std::move(line)}, triangles);
    }
    const float z = roadHeight(r);
    std::vector<Piece> out;
    for (const Version &v : versions) {
        Piece p = pieceOf(versions, v);
        const auto tol = float(toleranceOf(g.scale, v.first, s));
        for (const CutLine &line : v.lines)
            ribbon(p.mesh, line, float(w), tol, z, true);
        finishFill(p);
        // Outline (casing): a ribbon 1 m wider each side, just below the fill, darker: its own
        // feature (style class 16 + class) so the shader colours it without vertex data.
        for (const CutLine &line : v.lines)
            ribbon(p.casing(), line, float(w) + pack::kPrismOutlineWidthM, tol,
                   z - pack::kPrismOutlineDropM, false);
        finishBounds(p.casing());
        out.push_back(std::move(p));
    }
    return out;
}

// Open areas: flat water and green, woods as fuzzy volumes while they read as such; clipped to
// the extent, simplified per LOA, small ones leave the coarser LOAs. Water (lakes, rivers, the
// sea) is cut out of woods (thesis 3.8.2): no tree stands in it.
std::vector<Piece>
areaPieces(const Area &a, const Generalization &g, const SourceData &data, const Settings &s,
           std::size_t loaCount,
           const std::vector<std::pair<std::array<double, 4>, const Polygon *>> &waters) {
    std::vector<Polygon> clipped = clipToSurface({a.polygon}, data);
    if (a.cls == AreaClass::Wood) {
        std::vector<Polygon> cut;
        for (const Polygon &p : clipped) {
            const auto b = bounds(p);
            for (const auto &[wb, w] : waters)
                if (wb[0] < b[2] && wb[2] > b[0] && wb[1] < b[3] && wb[3] > b[1]) cut.push_back(*w);
        }
        if (!cut.empty()) clipped = clip::difference(clipped, cut);
    }
    // A road surface is drawn on the LOAs whose cells it bounds (weight 1), as roads are.
    std::size_t last = loaCount - 1;
    if (a.cls == AreaClass::Road)
        for (last = 0; last + 1 < loaCount && g.cellLoas[last].minWeight <= 1;)
            ++last;
    std::vector<Version> versions;
    for (std::size_t k = 0; k <= last && !clipped.empty(); ++k) {
        const double tol = toleranceOf(g.scale, k, s), px = pixelSizeM(loaRange(g.scale, k)[0], s);
        std::vector<Polygon> shape = k == 0 ? clipped : clip::simplify(clipped, tol);
        if (k > 0)
            std::erase_if(shape, [&](const Polygon &p) { return area(p) < kMinAreaPx2 * px * px; });
        if (shape.empty()) break;
        const bool fuzzy = a.cls == AreaClass::Wood && kWoodHeightM >= kFuzzyMinPx * px;
        addVersion(versions, k, std::move(shape), fuzzy);
    }
    std::vector<Piece> out;
    for (const Version &v : versions) {
        Piece p = pieceOf(versions, v);
        for (const Polygon &poly : v.shape)
            if (v.fuzzy)
                fuzzyWood(p.mesh, poly);
            else
                flat(p.mesh, poly,
                     a.cls == AreaClass::Water  ? 0.05f
                     : a.cls == AreaClass::Road ? 0.35f + 0.06f * float(a.roadStyle)
                                                : 0.1f);
        finishBounds(p.mesh);
        out.push_back(std::move(p));
    }
    return out;
}
} // namespace loamap::prep

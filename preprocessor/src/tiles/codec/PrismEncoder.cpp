// SPDX-License-Identifier: MIT
// LOAMAP_prisms (layout in Format.h): each item as rings and heights, its cap triangulation as
// indices (none for convex rings: a fan), deflated. Items that are not prisms (draped on
// terrain) or whose triangulation does not map back to their quantized rings go as meshes.
#include "tiles/codec/MeshEncoders.h"

#include <loamap/pack/Compress.h>
#include <loamap/pack/EarClip.h>
#include <loamap/pack/Format.h>
#include <loamap/pack/RoadRibbon.h>
#include <loamap/pack/Varint.h>
#include <loamap/pack/WoodCanopy.h>

#include <cmath>
#include <cstring>
#include <map>
#include <optional>

namespace loamap::prep {

namespace {

struct Quantized {
    std::vector<std::vector<std::array<std::int64_t, 2>>> rings;
    std::vector<std::uint32_t> cap; ///< explicit indices, or earClip's (not stored) with ears
    bool fan = false, ears = false;
};

// True when the single ring turns left everywhere and once around (a convex polygon).
bool convex(const std::vector<std::array<std::int64_t, 2>> &r) {
    double turning = 0.0;
    for (std::size_t i = 0, n = r.size(); i < n; ++i) {
        const auto &a = r[i], &b = r[(i + 1) % n], &c = r[(i + 2) % n];
        const double ux = double(b[0] - a[0]), uy = double(b[1] - a[1]);
        const double vx = double(c[0] - b[0]), vy = double(c[1] - b[1]);
        const double cross = ux * vy - uy * vx;
        if (cross < 0.0) return false;
        if (ux == 0.0 && uy == 0.0) continue;
        if (vx == 0.0 && vy == 0.0) continue;
        turning += std::atan2(cross, ux * vx + uy * vy);
    }
    return std::abs(turning - 2.0 * 3.14159265358979323846) < 1e-3;
}

std::optional<Quantized> quantize(const PrismPart &part, double q) {
    Quantized out;
    std::map<std::pair<double, double>, std::uint32_t> index;
    std::uint32_t n = 0;
    auto add = [&](const Ring &ring) {
        auto &r = out.rings.emplace_back();
        for (const glm::dvec2 &p : ring) {
            r.push_back({std::llround(p.x / q), std::llround(p.y / q)});
            index.emplace(std::make_pair(p.x, p.y), n++);
        }
    };
    add(part.polygon.outer);
    for (const Ring &h : part.polygon.holes)
        add(h);
    for (const auto &r : out.rings)
        if (r.size() < 3) return std::nullopt;
    if (out.rings.size() == 1 && convex(out.rings[0])) {
        out.fan = true;
        return out;
    }
    {
        // The decoder can clip this polygon itself: checked here, exactly, before it is trusted.
        std::vector<pack::IntPoint> points;
        std::vector<std::uint32_t> counts;
        for (const auto &r : out.rings) {
            points.insert(points.end(), r.begin(), r.end());
            counts.push_back(std::uint32_t(r.size()));
        }
        std::vector<std::uint32_t> ears = pack::earClipPolygon(points, counts);
        if (!ears.empty() && pack::coversPolygon(points, counts, ears)) {
            out.cap = std::move(ears);
            out.ears = true;
            return out;
        }
    }
    for (const auto &t : part.cap)
        for (const glm::dvec2 &p : t) {
            auto it = index.find({p.x, p.y});
            if (it == index.end()) return std::nullopt; // a point CGAL constructed
            out.cap.push_back(it->second);
        }
    return out;
}

struct Stream {
    pack::VarintWriter w, wx, wy; // structure, x deltas, y deltas (columns deflate better)
    std::int64_t x = 0, y = 0, z = 0;
    std::uint32_t id = 0, items = 0, triangles = 0, points = 0;
    double qxy, qz;

    void begin(std::uint32_t featureId, std::uint8_t type) {
        w.z(std::int64_t(featureId) - std::int64_t(id));
        id = featureId;
        w.u8(type);
        ++items;
    }

    void prism(std::uint32_t featureId, const PrismPart &part, const Quantized &qp) {
        const std::uint8_t type = part.outlined ? pack::kPrismTypeOutlined : pack::kPrismTypePrism;
        std::uint8_t flags = part.flags & std::uint8_t(pack::kPrismCap | pack::kPrismBottom |
                                                       pack::kPrismWalls | pack::kPrismFuzzy);
        if (qp.fan) flags |= pack::kPrismFan;
        if (qp.ears) flags |= pack::kPrismEars;
        begin(featureId, std::uint8_t(type | flags));
        const std::int64_t base = std::llround(part.baseM / qz);
        const std::int64_t rise =
            std::max<std::int64_t>(0, std::llround((part.topM - part.baseM) / qz));
        w.z(base);
        w.v(std::uint64_t(rise));
        w.v(qp.rings.size());
        for (const auto &r : qp.rings)
            w.v(r.size());
        std::uint32_t n = 0, walls = 0;
        for (const auto &r : qp.rings) {
            for (std::size_t i = 0; i < r.size(); ++i) {
                wx.z(r[i][0] - x), wy.z(r[i][1] - y);
                x = r[i][0], y = r[i][1];
                const auto &nx = r[(i + 1) % r.size()];
                walls += (nx[0] != r[i][0] || nx[1] != r[i][1]) ? 1 : 0;
            }
            n += std::uint32_t(r.size());
        }
        std::uint32_t capTris =
            qp.fan ? std::uint32_t(qp.rings[0].size() - 2) : std::uint32_t(qp.cap.size() / 3);
        if (!qp.fan && !qp.ears) {
            w.v(capTris);
            for (std::uint32_t k : qp.cap)
                w.v(k);
        }
        const std::uint32_t capCount =
            ((flags & pack::kPrismCap) ? 1 : 0) + ((flags & pack::kPrismBottom) ? 1 : 0);
        const std::uint32_t caps = capCount + (part.outlined ? 1 : 0);
        if ((flags & pack::kPrismFuzzy) && (flags & pack::kPrismCap)) {
            // A wood: the decoder grows its canopy (pack::woodCanopy) from the same floats.
            const pack::WoodMesh wood = canopyOf(qp);
            triangles += std::uint32_t(wood.indices.size() / 3);
            points += std::uint32_t(wood.positions.size());
            return;
        }
        triangles += capTris * caps + ((flags & pack::kPrismWalls) ? 2 * walls : 0);
        points += n * caps + ((flags & pack::kPrismWalls) ? 4 * walls : 0);
    }

    // The wood the decoder will make: its coordinates exactly as it computes them (the stored
    // quantum is in micrometres), its cap as it finds it.
    pack::WoodMesh canopyOf(const Quantized &qp) const {
        const double q = double(std::llround(qxy * 1e6)) * 1e-6;
        std::vector<glm::vec2> v;
        std::vector<std::uint32_t> counts, cap;
        for (const auto &r : qp.rings) {
            for (const auto &p : r)
                v.emplace_back(float(double(p[0]) * q), float(double(p[1]) * q));
            counts.push_back(std::uint32_t(r.size()));
        }
        if (qp.fan)
            for (std::uint32_t i = 1; i + 1 < counts[0]; ++i)
                cap.insert(cap.end(), {0u, i, i + 1});
        else
            cap = qp.cap;
        pack::WoodMesh wood;
        pack::woodCanopy(v, counts, cap, 0.0f, 1.0f, wood);
        return wood;
    }

    // A road's centre line; the decoder widens it (and adds the casing when outlined).
    void road(std::uint32_t featureId, const PrismPart &part) {
        std::vector<std::array<std::int64_t, 2>> q;
        for (const glm::dvec2 &p : part.line.points) {
            const std::array<std::int64_t, 2> c{std::llround(p.x / qxy), std::llround(p.y / qxy)};
            if (q.empty() || c != q.back()) q.push_back(c);
        }
        if (q.size() < 2) return; // shorter than the quantum: no surface
        const bool start = !part.line.cutStart, end = !part.line.cutEnd;
        begin(featureId, std::uint8_t(pack::kPrismTypeRoad | (start ? pack::kRoadRoundStart : 0) |
                                      (end ? pack::kRoadRoundEnd : 0) |
                                      (part.outlined ? pack::kRoadOutlined : 0)));
        const std::int64_t width = std::max<std::int64_t>(1, std::llround(part.halfWidthM / qz));
        const std::int64_t tol = std::max<std::int64_t>(1, std::llround(part.toleranceM / qz));
        w.z(std::llround(part.topM / qz));
        w.v(std::uint64_t(width)), w.v(std::uint64_t(tol)), w.v(q.size());
        for (const auto &c : q) {
            wx.z(c[0] - x), wy.z(c[1] - y);
            x = c[0], y = c[1];
        }
        // Counted as the decoder makes them, from the numbers it reads.
        const double sxy = double(std::llround(qxy * 1e6)) * 1e-6;
        const double sz = double(std::llround(qz * 1e6)) * 1e-6;
        std::vector<glm::vec2> line;
        for (const auto &c : q)
            line.emplace_back(float(double(c[0]) * sxy), float(double(c[1]) * sxy));
        pack::RibbonMesh r;
        if (part.outlined)
            pack::roadRibbon(line, float(double(width) * sz) + pack::kPrismOutlineWidthM,
                             float(double(tol) * sz), start, end, r);
        pack::roadRibbon(line, float(double(width) * sz), float(double(tol) * sz), start, end, r);
        triangles += std::uint32_t(r.indices.size() / 3);
        points += std::uint32_t(r.points.size());
    }

    void mesh(const ItemMesh &m) {
        begin(m.featureId, pack::kPrismTypeMesh);
        w.v(m.geo().positions.size());
        for (std::size_t i = 0; i < m.geo().positions.size(); ++i) {
            const glm::vec3 p = m.geo().positions[i];
            const std::int64_t qx = std::llround(p.x / qxy), qy = std::llround(p.y / qxy),
                               qzz = std::llround(p.z / qz);
            wx.z(qx - x), wy.z(qy - y), w.z(qzz - z);
            x = qx, y = qy, z = qzz;
            for (int c = 0; c < 3; ++c)
                w.u8(std::uint8_t(std::int8_t(
                    std::lround(std::clamp(m.geo().normals[i][c], -1.0f, 1.0f) * 127.0f))));
        }
        w.v(m.geo().indices.size() / 3);
        std::int64_t prev = 0;
        for (std::size_t k = 0; k < m.geo().indices.size() / 3 * 3; ++k) {
            w.z(std::int64_t(m.geo().indices[k]) - prev);
            prev = m.geo().indices[k];
        }
        triangles += std::uint32_t(m.geo().indices.size() / 3);
        points += std::uint32_t(m.geo().positions.size());
    }
};

} // namespace

Result<EncodedMesh> encodePrisms(const std::vector<const ItemMesh *> &items, double quantumXyM,
                                 double quantumZM) {
    Stream s;
    s.qxy = quantumXyM, s.qz = quantumZM;
    for (const ItemMesh *m : items) {
        if (m->casingOf != 0 && !m->geo().prisms.empty()) continue; // derived from its road's fill
        std::vector<std::optional<Quantized>> parts;
        bool ok = !m->geo().prisms.empty();
        for (const PrismPart &p : m->geo().prisms) {
            parts.push_back(p.isLine() ? Quantized{} : quantize(p, quantumXyM));
            ok = ok && parts.back().has_value();
        }
        // Triangles that are the prisms' own: a part that does not quantize goes as its own
        // mesh, the rest as prisms. Otherwise the whole item is a mesh.
        const bool partwise = m->geo().trianglesLeftOut && !m->geo().prisms.empty();
        if (!ok && !partwise) {
            ItemMesh scratch;
            if (m->hasIndices()) s.mesh(withTriangles(*m, scratch));
            continue;
        }
        for (std::size_t i = 0; i < parts.size(); ++i) {
            const PrismPart &part = m->geo().prisms[i];
            if (part.isLine())
                s.road(m->featureId, part);
            else if (parts[i])
                s.prism(m->featureId, part, *parts[i]);
            else if (const ItemMesh one = partTriangles(*m, part); one.hasIndices())
                s.mesh(one);
        }
    }
    pack::VarintWriter head;
    head.v(std::uint64_t(std::llround(quantumXyM * 1e6)));
    head.v(std::uint64_t(std::llround(quantumZM * 1e6)));
    head.v(s.items);
    head.v(s.w.bytes().size());
    head.v(s.wx.bytes().size());
    std::vector<std::uint8_t> plain = std::move(head.bytes());
    for (auto *col : {&s.w, &s.wx, &s.wy})
        plain.insert(plain.end(), col->bytes().begin(), col->bytes().end());
    if (plain.size() > pack::kMaxPrismPlainBytes)
        return fail(ErrorCode::InvalidArgument, "tile too large for LOAMAP_prisms");
    const std::vector<std::uint8_t> z = pack::compressBytes(plain);
    EncodedMesh out;
    out.extension = pack::kCodecPrismExtension;
    const std::uint32_t head32[2] = {pack::kPrismMagic, std::uint32_t(plain.size())};
    out.bytes.resize(8 + z.size());
    std::memcpy(out.bytes.data(), head32, 8);
    std::memcpy(out.bytes.data() + 8, z.data(), z.size());
    out.points = s.points;
    out.triangles = s.triangles;
    return out;
}

} // namespace loamap::prep

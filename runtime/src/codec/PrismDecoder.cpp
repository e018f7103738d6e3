// SPDX-License-Identifier: MIT
// LOAMAP_prisms (layout in Format.h): rings and heights, extruded here, in the decode workers.
#include "MeshCodecs.h"
#include "RingSimplify.h"

#include <loamap/pack/Compress.h>
#include <loamap/pack/EarClip.h>
#include <loamap/pack/Format.h>
#include <loamap/pack/Prisms.h>
#include <loamap/pack/RoadRibbon.h>
#include <loamap/pack/Varint.h>
#include <loamap/pack/WoodCanopy.h>

#include <cmath>
#include <cstring>

namespace loamap {

namespace {

constexpr std::int64_t kMaxCoordinate = std::int64_t(1) << 40; // in quanta: far beyond a city

// One pass over the items: the tile's own mesh and, when asked, its far versions (`far`: each
// with its tolerance in quanta, ascending), each item's rings and lines simplified within it.
struct FarMesh {
    double quanta = 0.0;
    TileMesh mesh;
};

class Extruder {
  public:
    Extruder(pack::VarintReader &meta, pack::VarintReader &xs, pack::VarintReader &ys,
             TileMesh &out, std::vector<FarMesh> &far)
        : mIn(meta), mXs(xs), mYs(ys), mOut(out), mFar(far) {}

    Result<void> run(double qxy, double qz, std::uint64_t items) {
        if (!(qxy > 0.0) || !(qz > 0.0) || qxy > 1000.0 || qz > 1000.0)
            return bad("prism tile header is invalid");
        if (items > mIn.remaining()) return bad("prism tile claims more items than its bytes");
        mQxy = qxy, mQz = qz;
        std::int64_t id = 0;
        for (std::uint64_t i = 0; i < items; ++i) {
            const std::int64_t delta = mIn.z();
            if (delta <= -std::int64_t(pack::kMaxFeatures) ||
                delta >= std::int64_t(pack::kMaxFeatures))
                return bad("prism item feature id out of the 24-bit range");
            id += delta;
            if (id <= 0 || id >= std::int64_t(pack::kMaxFeatures))
                return bad("prism item feature id out of the 24-bit range");
            mId = std::uint32_t(id);
            const std::uint8_t type = mIn.u8();
            const int kind = type & 3;
            auto r = kind == pack::kPrismTypePrism      ? prism(type, false)
                     : kind == pack::kPrismTypeOutlined ? prism(type, true)
                     : kind == pack::kPrismTypeMesh     ? mesh()
                                                        : road(type);
            if (!r) return r;
            if (mIn.failed() || mXs.failed() || mYs.failed())
                return bad("prism tile ends inside an item");
            if (mOut.positions.size() > pack::kMaxTileVertices)
                return bad("prism tile decodes to too many vertices");
            for (const FarMesh &f : mFar) // never more than the tile's own, whatever the bytes
                if (f.mesh.positions.size() > pack::kMaxTileVertices)
                    return bad("prism tile decodes to too many vertices");
        }
        if (mIn.remaining() != 0 || mXs.remaining() != 0 || mYs.remaining() != 0)
            return bad("prism tile has trailing bytes");
        return {};
    }

  private:
    static Result<void> bad(const char *what) { return fail(ErrorCode::BadFormat, what); }

    // Adds a delta to a running coordinate, refusing anything that would leave +-2^40 (so no
    // addition can overflow, whatever the bytes say).
    static bool step(pack::VarintReader &in, std::int64_t &c) {
        const std::int64_t d = in.z();
        if (d <= -2 * kMaxCoordinate || d >= 2 * kMaxCoordinate) return false;
        c += d;
        return c > -kMaxCoordinate && c < kMaxCoordinate;
    }

    std::uint32_t vertex(TileMesh &out, glm::vec3 p, glm::vec3 n) const {
        out.positions.push_back(p);
        out.normals.push_back(n);
        out.featureIds.push_back(mId);
        return std::uint32_t(out.positions.size() - 1);
    }

    // A polygon: its rings as consecutive runs of points (outer, then holes), in quanta and in
    // metres, and its cap's triangles.
    struct Polygon {
        std::vector<pack::IntPoint> ints;
        std::vector<std::uint32_t> counts;
        std::vector<glm::vec2> v;
        std::vector<std::uint32_t> cap;
    };

    // The outline (casing) of a flat part, feature id + 1: each ring offset outward (right of
    // its edges: outside for counter-clockwise outers and clockwise holes), mitred.
    void outline(TileMesh &out, const Polygon &g, float z) const {
        const auto first = std::uint32_t(out.positions.size());
        auto right = [](glm::vec2 d) {
            const float len = std::sqrt(d.x * d.x + d.y * d.y);
            return len > 0.0f ? glm::vec2(d.y, -d.x) / len : glm::vec2(0.0f);
        };
        const std::vector<glm::vec2> &v = g.v;
        std::size_t at = 0;
        for (std::uint32_t n : g.counts) {
            for (std::uint32_t i = 0; i < n; ++i) {
                // The nearest distinct neighbours (quantized rings may repeat a point).
                const glm::vec2 p = v[at + i];
                glm::vec2 a = p, b = p;
                for (std::uint32_t k = 1; k < n && a == p; ++k)
                    a = v[at + (i + n - k) % n];
                for (std::uint32_t k = 1; k < n && b == p; ++k)
                    b = v[at + (i + k) % n];
                const glm::vec2 n1 = right(p - a), n2 = right(b - p);
                const glm::vec2 m = n1 + n2;
                const float along = glm::dot(m, n1);
                const glm::vec2 miter = along > 0.25f ? m / along : n1; // at most ~2.8 widths
                vertex(out, glm::vec3(p + pack::kPrismOutlineWidthM * miter, z),
                       glm::vec3(0, 0, 1));
            }
            at += n;
        }
        for (std::size_t k = first; k < out.featureIds.size(); ++k)
            out.featureIds[k] = std::min(mId + 1, pack::kMaxFeatures - 1);
        for (std::uint32_t k : g.cap)
            out.indices.push_back(first + k);
    }

    Result<void> prism(std::uint8_t flags, bool outlined) {
        const float base = float(double(mIn.z()) * mQz);
        const float top = base + float(double(mIn.v()) * mQz);
        const std::uint64_t rings = mIn.v();
        if (mIn.failed() || rings == 0 || rings > mIn.remaining())
            return bad("prism item ring count is invalid");
        Polygon g;
        g.counts.resize(rings);
        std::uint64_t total = 0;
        for (auto &c : g.counts) {
            const std::uint64_t n = mIn.v();
            if (n < 3 || n > mXs.remaining()) return bad("prism ring vertex count is invalid");
            c = std::uint32_t(n);
            total += n;
        }
        if (total > mXs.remaining() || total > mYs.remaining()) // a byte per coordinate at least
            return bad("prism item claims more vertices than its bytes");
        g.v.resize(total);
        g.ints.resize(total);
        for (std::size_t k = 0; k < total; ++k) {
            if (!step(mXs, mX) || !step(mYs, mY)) return bad("prism vertex out of range");
            g.ints[k] = {mX, mY};
            g.v[k] = glm::vec2(float(double(mX) * mQxy), float(double(mY) * mQxy));
        }
        if (flags & pack::kPrismEars) {
            // Checked by the writer; a forged ring that does not clip gets no cap.
            g.cap = pack::earClipPolygon(g.ints, g.counts);
        } else if (flags & pack::kPrismFan) {
            for (std::uint32_t i = 1; i + 1 < g.counts[0]; ++i)
                g.cap.insert(g.cap.end(), {0u, i, i + 1});
        } else {
            const std::uint64_t t = mIn.v();
            if (t > mIn.remaining() / 3) return bad("prism cap claims more triangles than bytes");
            g.cap.resize(t * 3);
            for (auto &k : g.cap) {
                const std::uint64_t idx = mIn.v();
                if (idx >= total) return bad("prism cap index out of range");
                k = std::uint32_t(idx);
            }
        }
        extrude(mOut, flags, outlined, base, top, g);
        // A wood's relief: its canopy's heights within a fifth of its height of the top, its
        // outline jittered by at most a fifth of the canopy's spacing.
        const bool wood = (flags & pack::kPrismFuzzy) && (flags & pack::kPrismCap);
        float bumpM = 0.0f, jitterM = 0.0f;
        if (wood) {
            double area = 0.0;
            for (std::uint32_t i = 0, n = g.counts[0]; i < n; ++i)
                area +=
                    double(g.v[i].x) * g.v[(i + 1) % n].y - double(g.v[(i + 1) % n].x) * g.v[i].y;
            bumpM = 0.2f * (top - base), jitterM = pack::canopySpacingM(float(0.5 * area)) / 5.0f;
        }
        for (FarMesh &f : mFar) {
            const float t = float(f.quanta * mQxy);
            // Where the relief is within the tolerance (the jitter within half of it, the ring
            // simplified within the other half), a wood is a plain prism at its top; where
            // only its bumps are, its jittered outline without the canopy's inner points.
            const bool plain = wood && bumpM <= t && jitterM <= 0.5f * t;
            const bool relief = !(wood && bumpM <= t);
            Polygon c = g;
            if (!coarsen(c, plain ? 0.5 * f.quanta : f.quanta)) break; // within it of nothing
            // A far version is drawn where its tolerance is under a pixel: an outline
            // narrower than that would be under a pixel too.
            extrude(f.mesh, plain ? std::uint8_t(flags & ~pack::kPrismFuzzy) : flags,
                    outlined && pack::kPrismOutlineWidthM > t, base, top, c, relief);
        }
        return {};
    }

    // The polygon's surfaces into `out`: outline, wood canopy or cap, bottom, walls.
    void extrude(TileMesh &out, std::uint8_t flags, bool outlined, float base, float top,
                 const Polygon &g, bool relief = true) const {
        const bool fuzzy = flags & pack::kPrismFuzzy;
        auto topZ = [&](glm::vec2 p) {
            return fuzzy ? base + (top - base) * (0.8f + 0.4f * pack::prismNoise(p.x, p.y)) : top;
        };
        const std::vector<glm::vec2> &v = g.v;
        if (outlined) outline(out, g, top - pack::kPrismOutlineDropM);
        if (fuzzy && (flags & pack::kPrismCap)) { // a wood: canopy and walls (3.8.2)
            pack::WoodMesh wood;
            pack::woodCanopy(v, g.counts, g.cap, base, top, wood, relief);
            const auto first = std::uint32_t(out.positions.size());
            out.positions.insert(out.positions.end(), wood.positions.begin(), wood.positions.end());
            out.normals.insert(out.normals.end(), wood.normals.begin(), wood.normals.end());
            out.featureIds.resize(out.positions.size(), mId);
            for (std::uint32_t k : wood.indices)
                out.indices.push_back(first + k);
            return;
        }
        if (flags & pack::kPrismCap) {
            const auto first = std::uint32_t(out.positions.size());
            for (glm::vec2 p : v)
                vertex(out, glm::vec3(p, topZ(p)), glm::vec3(0, 0, 1));
            for (std::uint32_t k : g.cap)
                out.indices.push_back(first + k);
        }
        if (flags & pack::kPrismBottom) {
            const auto first = std::uint32_t(out.positions.size());
            for (glm::vec2 p : v)
                vertex(out, glm::vec3(p, base), glm::vec3(0, 0, -1));
            for (std::size_t t = 0; t + 2 < g.cap.size(); t += 3)
                out.indices.insert(out.indices.end(),
                                   {first + g.cap[t], first + g.cap[t + 2], first + g.cap[t + 1]});
        }
        if (flags & pack::kPrismWalls) {
            std::size_t at = 0;
            for (std::uint32_t n : g.counts) {
                for (std::uint32_t i = 0; i < n; ++i) {
                    const glm::vec2 p = v[at + i], q = v[at + (i + 1) % n];
                    const glm::vec2 d = q - p;
                    const float len = std::sqrt(d.x * d.x + d.y * d.y);
                    if (len < 1e-6f) continue;
                    const glm::vec3 normal(d.y / len, -d.x / len, 0.0f);
                    const std::uint32_t a = vertex(out, glm::vec3(p, base), normal);
                    vertex(out, glm::vec3(q, base), normal);
                    vertex(out, glm::vec3(q, topZ(q)), normal);
                    vertex(out, glm::vec3(p, topZ(p)), normal);
                    out.indices.insert(out.indices.end(), {a, a + 1, a + 2, a, a + 2, a + 3});
                }
                at += n;
            }
        }
    }

    // The polygon simplified within `quanta`: each ring Douglas-Peucker-simplified (a hole
    // within it of nothing left out) and the cap clipped again. False when the outer ring is
    // left with nothing; the polygon as it was where the simplified one does not clip (it
    // crosses itself).
    bool coarsen(Polygon &g, double quanta) const {
        Polygon out;
        std::size_t at = 0;
        for (std::size_t r = 0; r < g.counts.size(); at += g.counts[r++]) {
            const std::vector<pack::IntPoint> ring =
                simplifyRing(std::span(g.ints).subspan(at, g.counts[r]), quanta);
            if (ring.empty() && r == 0) return false;
            if (ring.empty()) continue;
            out.ints.insert(out.ints.end(), ring.begin(), ring.end());
            out.counts.push_back(std::uint32_t(ring.size()));
        }
        if (out.ints.size() == g.ints.size()) return true;
        out.cap = pack::earClipPolygon(out.ints, out.counts);
        if (out.cap.empty()) return true;
        out.v.resize(out.ints.size());
        for (std::size_t k = 0; k < out.ints.size(); ++k)
            out.v[k] = glm::vec2(float(double(out.ints[k][0]) * mQxy),
                                 float(double(out.ints[k][1]) * mQxy));
        g = std::move(out);
        return true;
    }

    // A road's centre line, widened here (pack::roadRibbon), with its casing when outlined.
    Result<void> road(std::uint8_t flags) {
        const double z = double(mIn.z()) * mQz;
        const double halfWidth = double(mIn.v()) * mQz, tolerance = double(mIn.v()) * mQz;
        const std::uint64_t n = mIn.v();
        if (mIn.failed() || !(halfWidth > 0.0) || halfWidth > pack::kRoadMaxHalfWidthM ||
            std::abs(z) > 1e5)
            return bad("prism road width or height is invalid");
        if (n < 2 || n > mXs.remaining() || n > mYs.remaining())
            return bad("prism road point count is invalid");
        // At most a quad and a finest join per point, two ribbons: bounded before they are made.
        if ((n + 2) * 2 * 70 >
            pack::kMaxTileVertices -
                std::min<std::size_t>(mOut.positions.size(), pack::kMaxTileVertices))
            return bad("prism tile decodes to too many vertices");
        std::vector<glm::vec2> line(n);
        for (glm::vec2 &p : line) {
            if (!step(mXs, mX) || !step(mYs, mY)) return bad("prism road point out of range");
            p = glm::vec2(float(double(mX) * mQxy), float(double(mY) * mQxy));
        }
        widen(mOut, line, flags, float(z), float(halfWidth), float(tolerance),
              flags & pack::kRoadOutlined);
        for (FarMesh &f : mFar) { // the line and its joins coarser; casings as outlines above
            const float far = float(f.quanta * mQxy);
            widen(f.mesh, simplifyLine(line, far), flags, float(z), float(halfWidth),
                  std::max(float(tolerance), far),
                  (flags & pack::kRoadOutlined) && pack::kPrismOutlineWidthM > far);
        }
        return {};
    }

    void widen(TileMesh &out, const std::vector<glm::vec2> &line, std::uint8_t flags, float z,
               float halfWidth, float tolerance, bool casing) const {
        const bool start = flags & pack::kRoadRoundStart, end = flags & pack::kRoadRoundEnd;
        auto add = [&](float w, float height, std::uint32_t id) {
            pack::RibbonMesh r;
            pack::roadRibbon(line, w, tolerance, start, end, r);
            const auto first = std::uint32_t(out.positions.size());
            for (glm::vec2 p : r.points) {
                out.positions.emplace_back(p, height);
                out.normals.emplace_back(0.0f, 0.0f, 1.0f);
                out.featureIds.push_back(id);
            }
            for (std::uint32_t k : r.indices)
                out.indices.push_back(first + k);
            out.lineWidthsM.emplace_back(id, 2.0f * w); // its own width on the ground
        };
        if (casing)
            add(halfWidth + pack::kPrismOutlineWidthM, z - pack::kPrismOutlineDropM,
                std::min(mId + 1, pack::kMaxFeatures - 1));
        add(halfWidth, z, mId);
    }

    // A mesh item as it is, in every version.
    Result<void> mesh() {
        const std::uint64_t n = mIn.v();
        if (n > mIn.remaining() / 4 || n > mXs.remaining() || n > mYs.remaining())
            return bad("prism mesh claims more vertices than bytes");
        const auto first = std::uint32_t(mOut.positions.size());
        for (std::uint64_t i = 0; i < n; ++i) {
            if (!step(mXs, mX) || !step(mYs, mY) || !step(mIn, mZ))
                return bad("prism mesh vertex out of range");
            glm::vec3 normal;
            for (int c = 0; c < 3; ++c)
                normal[c] = float(std::int8_t(mIn.u8()));
            const float len = std::sqrt(glm::dot(normal, normal));
            normal = len > 0.0f ? normal / len : glm::vec3(0, 0, 1);
            vertex(mOut,
                   glm::vec3(float(double(mX) * mQxy), float(double(mY) * mQxy),
                             float(double(mZ) * mQz)),
                   normal);
        }
        const std::uint64_t t = mIn.v();
        if (t > mIn.remaining() / 3) return bad("prism mesh claims more triangles than bytes");
        const auto firstIndex = mOut.indices.size();
        std::int64_t index = 0;
        for (std::uint64_t k = 0; k < t * 3; ++k) {
            const std::int64_t delta = mIn.z();
            if (delta <= -std::int64_t(n) || delta >= std::int64_t(n))
                return bad("prism mesh index out of range");
            index += delta;
            if (index < 0 || std::uint64_t(index) >= n) return bad("prism mesh index out of range");
            mOut.indices.push_back(first + std::uint32_t(index));
        }
        for (FarMesh &f : mFar) {
            TileMesh &o = f.mesh;
            const auto at = std::uint32_t(o.positions.size());
            o.positions.insert(o.positions.end(), mOut.positions.begin() + first,
                               mOut.positions.end());
            o.normals.insert(o.normals.end(), mOut.normals.begin() + first, mOut.normals.end());
            o.featureIds.insert(o.featureIds.end(), mOut.featureIds.begin() + first,
                                mOut.featureIds.end());
            for (std::size_t k = firstIndex; k < mOut.indices.size(); ++k)
                o.indices.push_back(mOut.indices[k] - first + at);
        }
        return {};
    }

    pack::VarintReader &mIn, &mXs, &mYs; // structure, x deltas, y deltas
    TileMesh &mOut;
    std::vector<FarMesh> &mFar;
    double mQxy = 1.0, mQz = 1.0;
    std::int64_t mX = 0, mY = 0, mZ = 0;
    std::uint32_t mId = 0;
};

} // namespace

Result<TileMesh> decodePrisms(const GlbPrimitive &glb, const nlohmann::json &ext,
                              const TileDecode &how) {
    auto bytes = bufferViewBytes(glb, intMember(ext, "bufferView"));
    if (!bytes) return fail(ErrorCode::BadFormat, "prisms " + bytes.error().message);
    std::uint32_t magic = 0, size = 0;
    if (bytes->size() < 8) return fail(ErrorCode::BadFormat, "prism stream is truncated");
    std::memcpy(&magic, bytes->data(), 4);
    std::memcpy(&size, bytes->data() + 4, 4);
    if (magic != pack::kPrismMagic) return fail(ErrorCode::BadFormat, "prism stream bad magic");
    if (size > pack::kMaxPrismPlainBytes)
        return fail(ErrorCode::BadFormat, "prism stream is implausibly large");
    auto plain = pack::decompressBytes(bytes->subspan(8), size);
    if (!plain) return fail(ErrorCode::BadFormat, "prism stream: " + plain.error().message);
    return decodePrismStream(*plain, how);
}

Result<TileMesh> decodePrismStream(std::span<const std::uint8_t> plain, const TileDecode &how) {
    pack::VarintReader head(plain);
    const double qxy = double(head.v()) * 1e-6, qz = double(head.v()) * 1e-6;
    const std::uint64_t items = head.v(), metaBytes = head.v(), xBytes = head.v();
    const std::size_t at = plain.size() - head.remaining();
    if (head.failed() || metaBytes > head.remaining() || xBytes > head.remaining() - metaBytes)
        return fail(ErrorCode::BadFormat, "prism tile header is invalid");
    pack::VarintReader meta(plain.subspan(at, metaBytes));
    pack::VarintReader xs(plain.subspan(at + metaBytes, xBytes));
    pack::VarintReader ys(plain.subspan(at + metaBytes + xBytes));
    TileMesh out;
    std::vector<FarMesh> far;
    if (how.farVersions)
        for (const double quanta : {2.0, 4.0, 8.0, 16.0})
            far.push_back({quanta, {}});
    if (auto r = Extruder(meta, xs, ys, out, far).run(qxy, qz, items); !r)
        return tl::unexpected(r.error());
    // The far versions after the tile's own, each where it saves a fifth of the triangles of
    // the version before.
    std::size_t vertices = out.positions.size(), indices = out.indices.size();
    for (const FarMesh &f : far)
        vertices += f.mesh.positions.size(), indices += f.mesh.indices.size();
    out.positions.reserve(vertices), out.normals.reserve(vertices);
    out.featureIds.reserve(vertices), out.indices.reserve(indices);
    std::size_t last = out.indices.size();
    for (FarMesh &f : far) {
        if (double(f.mesh.indices.size()) > 0.8 * double(last)) continue;
        const auto base = std::uint32_t(out.positions.size());
        const auto first = std::uint32_t(out.indices.size());
        out.positions.insert(out.positions.end(), f.mesh.positions.begin(), f.mesh.positions.end());
        out.normals.insert(out.normals.end(), f.mesh.normals.begin(), f.mesh.normals.end());
        out.featureIds.insert(out.featureIds.end(), f.mesh.featureIds.begin(),
                              f.mesh.featureIds.end());
        for (std::uint32_t k : f.mesh.indices)
            out.indices.push_back(base + k);
        out.versions.push_back(
            {float(f.quanta * qxy), first, std::uint32_t(f.mesh.indices.size())});
        last = f.mesh.indices.size();
    }
    return out;
}

} // namespace loamap

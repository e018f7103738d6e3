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

class Extruder {
  public:
    /** `simplify`: 0, or the tolerance (in quanta) the rings and lines are simplified within,
     *  for a far version of the tile. */
    Extruder(pack::VarintReader &meta, pack::VarintReader &xs, pack::VarintReader &ys,
             TileMesh &out, double simplify = 0.0)
        : mIn(meta), mXs(xs), mYs(ys), mOut(out), mSimplify(simplify) {}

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

    std::uint32_t vertex(glm::vec3 p, glm::vec3 n) {
        mOut.positions.push_back(p);
        mOut.normals.push_back(n);
        mOut.featureIds.push_back(mId);
        return std::uint32_t(mOut.positions.size() - 1);
    }

    // The outline (casing) of a flat part, feature id + 1: each ring offset outward (right of
    // its edges: outside for counter-clockwise outers and clockwise holes), mitred.
    void outline(const std::vector<glm::vec2> &v, const std::vector<std::uint32_t> &counts,
                 const std::vector<std::uint32_t> &cap, float z) {
        const auto first = std::uint32_t(mOut.positions.size());
        auto right = [](glm::vec2 d) {
            const float len = std::sqrt(d.x * d.x + d.y * d.y);
            return len > 0.0f ? glm::vec2(d.y, -d.x) / len : glm::vec2(0.0f);
        };
        std::size_t at = 0;
        for (std::uint32_t n : counts) {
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
                vertex(glm::vec3(p + pack::kPrismOutlineWidthM * miter, z), glm::vec3(0, 0, 1));
            }
            at += n;
        }
        for (std::size_t k = first; k < mOut.featureIds.size(); ++k)
            mOut.featureIds[k] = std::min(mId + 1, pack::kMaxFeatures - 1);
        for (std::uint32_t k : cap)
            mOut.indices.push_back(first + k);
    }

    Result<void> prism(std::uint8_t flags, bool outlined) {
        const float base = float(double(mIn.z()) * mQz);
        const float top = base + float(double(mIn.v()) * mQz);
        const std::uint64_t rings = mIn.v();
        if (mIn.failed() || rings == 0 || rings > mIn.remaining())
            return bad("prism item ring count is invalid");
        std::vector<std::uint32_t> counts(rings);
        std::uint64_t total = 0;
        for (auto &c : counts) {
            const std::uint64_t n = mIn.v();
            if (n < 3 || n > mXs.remaining()) return bad("prism ring vertex count is invalid");
            c = std::uint32_t(n);
            total += n;
        }
        if (total > mXs.remaining() || total > mYs.remaining()) // a byte per coordinate at least
            return bad("prism item claims more vertices than its bytes");
        std::vector<glm::vec2> v(total);
        std::vector<pack::IntPoint> ints(total);
        for (std::size_t k = 0; k < total; ++k) {
            if (!step(mXs, mX) || !step(mYs, mY)) return bad("prism vertex out of range");
            ints[k] = {mX, mY};
            v[k] = glm::vec2(float(double(mX) * mQxy), float(double(mY) * mQxy));
        }
        const bool fuzzy = flags & pack::kPrismFuzzy;
        auto topZ = [&](glm::vec2 p) {
            return fuzzy ? base + (top - base) * (0.8f + 0.4f * pack::prismNoise(p.x, p.y)) : top;
        };
        std::vector<std::uint32_t> cap;
        if (flags & pack::kPrismEars) {
            // Checked by the writer; a forged ring that does not clip gets no cap.
            cap = pack::earClipPolygon(ints, counts);
        } else if (flags & pack::kPrismFan) {
            for (std::uint32_t i = 1; i + 1 < counts[0]; ++i)
                cap.insert(cap.end(), {0u, i, i + 1});
        } else {
            const std::uint64_t t = mIn.v();
            if (t > mIn.remaining() / 3) return bad("prism cap claims more triangles than bytes");
            cap.resize(t * 3);
            for (auto &k : cap) {
                const std::uint64_t idx = mIn.v();
                if (idx >= total) return bad("prism cap index out of range");
                k = std::uint32_t(idx);
            }
        }
        if (mSimplify > 0.0 && !coarsen(ints, counts, v, cap))
            return {}; // within the tolerance of nothing: not in the far version
        // A far version is drawn where its tolerance is under a pixel: an outline narrower
        // than that would be under a pixel too.
        if (outlined && pack::kPrismOutlineWidthM > mSimplify * mQxy)
            outline(v, counts, cap, top - pack::kPrismOutlineDropM);
        if (fuzzy && (flags & pack::kPrismCap)) { // a wood: canopy and walls (3.8.2)
            pack::WoodMesh wood;
            pack::woodCanopy(v, counts, cap, base, top, wood);
            const auto first = std::uint32_t(mOut.positions.size());
            mOut.positions.insert(mOut.positions.end(), wood.positions.begin(),
                                  wood.positions.end());
            mOut.normals.insert(mOut.normals.end(), wood.normals.begin(), wood.normals.end());
            mOut.featureIds.resize(mOut.positions.size(), mId);
            for (std::uint32_t k : wood.indices)
                mOut.indices.push_back(first + k);
            return {};
        }
        if (flags & pack::kPrismCap) {
            const auto first = std::uint32_t(mOut.positions.size());
            for (glm::vec2 p : v)
                vertex(glm::vec3(p, topZ(p)), glm::vec3(0, 0, 1));
            for (std::uint32_t k : cap)
                mOut.indices.push_back(first + k);
        }
        if (flags & pack::kPrismBottom) {
            const auto first = std::uint32_t(mOut.positions.size());
            for (glm::vec2 p : v)
                vertex(glm::vec3(p, base), glm::vec3(0, 0, -1));
            for (std::size_t t = 0; t + 2 < cap.size(); t += 3)
                mOut.indices.insert(mOut.indices.end(),
                                    {first + cap[t], first + cap[t + 2], first + cap[t + 1]});
        }
        if (flags & pack::kPrismWalls) {
            std::size_t at = 0;
            for (std::uint32_t n : counts) {
                for (std::uint32_t i = 0; i < n; ++i) {
                    const glm::vec2 p = v[at + i], q = v[at + (i + 1) % n];
                    const glm::vec2 d = q - p;
                    const float len = std::sqrt(d.x * d.x + d.y * d.y);
                    if (len < 1e-6f) continue;
                    const glm::vec3 normal(d.y / len, -d.x / len, 0.0f);
                    const std::uint32_t a = vertex(glm::vec3(p, base), normal);
                    vertex(glm::vec3(q, base), normal);
                    vertex(glm::vec3(q, topZ(q)), normal);
                    vertex(glm::vec3(p, topZ(p)), normal);
                    mOut.indices.insert(mOut.indices.end(), {a, a + 1, a + 2, a, a + 2, a + 3});
                }
                at += n;
            }
        }
        return {};
    }

    // A far version's polygon: each ring simplified within the tolerance (a hole within it of
    // nothing left out) and the cap clipped again. False when the outer ring is left with
    // nothing; the polygon as it was where the simplified one does not clip (it crosses itself).
    bool coarsen(std::vector<pack::IntPoint> &ints, std::vector<std::uint32_t> &counts,
                 std::vector<glm::vec2> &v, std::vector<std::uint32_t> &cap) const {
        std::vector<pack::IntPoint> out;
        std::vector<std::uint32_t> outCounts;
        std::size_t at = 0;
        for (std::size_t r = 0; r < counts.size(); at += counts[r++]) {
            const std::vector<pack::IntPoint> ring =
                simplifyRing(std::span(ints).subspan(at, counts[r]), mSimplify);
            if (ring.empty() && r == 0) return false;
            if (ring.empty()) continue;
            out.insert(out.end(), ring.begin(), ring.end());
            outCounts.push_back(std::uint32_t(ring.size()));
        }
        if (out.size() == ints.size()) return true;
        std::vector<std::uint32_t> outCap = pack::earClipPolygon(out, outCounts);
        if (outCap.empty()) return true;
        ints = std::move(out), counts = std::move(outCounts), cap = std::move(outCap);
        v.resize(ints.size());
        for (std::size_t k = 0; k < ints.size(); ++k)
            v[k] = glm::vec2(float(double(ints[k][0]) * mQxy), float(double(ints[k][1]) * mQxy));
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
        const bool start = flags & pack::kRoadRoundStart, end = flags & pack::kRoadRoundEnd;
        const float far = float(mSimplify * mQxy); // a far version: the line and joins coarser
        if (far > 0.0f) line = simplifyLine(line, far);
        auto add = [&](float w, float height, std::uint32_t id) {
            pack::RibbonMesh r;
            pack::roadRibbon(line, w, std::max(float(tolerance), far), start, end, r);
            const auto first = std::uint32_t(mOut.positions.size());
            for (glm::vec2 p : r.points) {
                mOut.positions.emplace_back(p, height);
                mOut.normals.emplace_back(0.0f, 0.0f, 1.0f);
                mOut.featureIds.push_back(id);
            }
            for (std::uint32_t k : r.indices)
                mOut.indices.push_back(first + k);
        };
        if ((flags & pack::kRoadOutlined) && pack::kPrismOutlineWidthM > far) // as prisms' above
            add(float(halfWidth) + pack::kPrismOutlineWidthM, float(z) - pack::kPrismOutlineDropM,
                std::min(mId + 1, pack::kMaxFeatures - 1));
        add(float(halfWidth), float(z), mId);
        return {};
    }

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
            vertex(glm::vec3(float(double(mX) * mQxy), float(double(mY) * mQxy),
                             float(double(mZ) * mQz)),
                   normal);
        }
        const std::uint64_t t = mIn.v();
        if (t > mIn.remaining() / 3) return bad("prism mesh claims more triangles than bytes");
        std::int64_t index = 0;
        for (std::uint64_t k = 0; k < t * 3; ++k) {
            const std::int64_t delta = mIn.z();
            if (delta <= -std::int64_t(n) || delta >= std::int64_t(n))
                return bad("prism mesh index out of range");
            index += delta;
            if (index < 0 || std::uint64_t(index) >= n) return bad("prism mesh index out of range");
            mOut.indices.push_back(first + std::uint32_t(index));
        }
        return {};
    }

    pack::VarintReader &mIn, &mXs, &mYs; // structure, x deltas, y deltas
    TileMesh &mOut;
    double mSimplify = 0.0;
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
    if (auto r = Extruder(meta, xs, ys, out).run(qxy, qz, items); !r)
        return tl::unexpected(r.error());
    if (!how.farVersions) return out;
    // The far versions, from the same (now checked) bytes: each appended where it saves a
    // fifth of the triangles of the version before.
    std::size_t last = out.indices.size();
    for (const double quanta : {4.0, 16.0}) {
        pack::VarintReader m2(plain.subspan(at, metaBytes));
        pack::VarintReader x2(plain.subspan(at + metaBytes, xBytes));
        pack::VarintReader y2(plain.subspan(at + metaBytes + xBytes));
        TileMesh far;
        if (!Extruder(m2, x2, y2, far, quanta).run(qxy, qz, items)) break;
        if (double(far.indices.size()) > 0.8 * double(last)) continue;
        const auto base = std::uint32_t(out.positions.size());
        const auto first = std::uint32_t(out.indices.size());
        out.positions.insert(out.positions.end(), far.positions.begin(), far.positions.end());
        out.normals.insert(out.normals.end(), far.normals.begin(), far.normals.end());
        out.featureIds.insert(out.featureIds.end(), far.featureIds.begin(), far.featureIds.end());
        for (std::uint32_t k : far.indices)
            out.indices.push_back(base + k);
        out.versions.push_back({float(quanta * qxy), first, std::uint32_t(far.indices.size())});
        last = far.indices.size();
    }
    return out;
}

} // namespace loamap

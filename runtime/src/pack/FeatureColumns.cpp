// SPDX-License-Identifier: MIT
#include "FeatureColumns.h"

#include <loamap/pack/Varint.h>

#include <algorithm>
#include <cmath>

namespace loamap::pack {

namespace {

constexpr double kBoundsQuantum = kFeatureBoundsQuantumM;
constexpr double kHeightQuantum = kFeatureHeightQuantumM;

std::int64_t heightQ(float v) { return std::llround(double(v) / kHeightQuantum); }

} // namespace

std::vector<std::uint8_t> encodeFeatureColumns(const std::vector<Feature> &fs,
                                               std::string &strings) {
    VarintWriter w;
    std::uint32_t prevId = 0;
    for (const Feature &f : fs)
        w.v(f.id - prevId), prevId = f.id;
    for (const Feature &f : fs)
        w.u8(std::uint8_t(f.kind));
    for (const Feature &f : fs)
        w.u8(f.loa);
    for (const Feature &f : fs)
        w.u8(f.lastLoa);
    for (const Feature &f : fs)
        w.u8(f.flags);
    for (const Feature &f : fs)
        w.u8(f.styleClass);
    // Neighbours in id order mostly generalize to the same block: each target from the last.
    std::int64_t prevTarget = 0;
    for (const Feature &f : fs) {
        if (!f.generalizesTo) {
            w.v(0);
            continue;
        }
        w.v(zigzag(std::int64_t(f.generalizesTo) - prevTarget) + 1);
        prevTarget = f.generalizesTo;
    }
    for (const Feature &f : fs)
        w.v(f.landmarkIndex == kNoLandmark ? 0 : std::uint64_t(f.landmarkIndex) + 1);
    // Bounds widened to the quantum grid (they still contain the feature).
    std::int64_t px = 0, py = 0;
    for (const Feature &f : fs) {
        const std::int64_t x0 = std::int64_t(std::floor(f.boundsM[0] / kBoundsQuantum)),
                           y0 = std::int64_t(std::floor(f.boundsM[1] / kBoundsQuantum));
        const std::int64_t x1 = std::int64_t(std::ceil(f.boundsM[2] / kBoundsQuantum)),
                           y1 = std::int64_t(std::ceil(f.boundsM[3] / kBoundsQuantum));
        w.z(x0 - px), w.z(y0 - py);
        w.v(std::uint64_t(std::max<std::int64_t>(0, x1 - x0)));
        w.v(std::uint64_t(std::max<std::int64_t>(0, y1 - y0)));
        px = x0, py = y0;
    }
    for (const Feature &f : fs)
        w.z(heightQ(f.baseM));
    for (const Feature &f : fs)
        w.z(heightQ(f.heightM));
    for (const Feature &f : fs)
        w.z(heightQ(f.sigmaM));
    std::uint64_t prevOsm = 0; // deltas wrap (defined for unsigned); the reader wraps back
    for (const Feature &f : fs)
        w.z(std::int64_t(std::uint64_t(f.osmId) - prevOsm)), prevOsm = std::uint64_t(f.osmId);
    for (const Feature &f : fs) {
        w.v(f.name.size());
        strings += f.name;
    }
    return std::move(w.bytes());
}

Result<std::vector<Feature>> decodeFeatureColumns(std::span<const std::uint8_t> payload,
                                                  std::uint32_t count,
                                                  std::span<const std::uint8_t> strings) {
    if (count > payload.size()) // every feature takes at least a byte per column
        return fail(ErrorCode::BadFormat, "feature section shorter than its record count");
    VarintReader r(payload);
    std::vector<Feature> fs(count);
    std::uint64_t id = 0;
    for (Feature &f : fs) {
        id += r.v();
        if (id >= kMaxFeatures) return fail(ErrorCode::BadFormat, "feature id out of range");
        f.id = std::uint32_t(id);
    }
    for (Feature &f : fs) {
        const std::uint8_t kind = r.u8();
        if (kind >= kFeatureKindCount)
            return fail(ErrorCode::BadFormat, "unknown feature kind " + std::to_string(kind));
        f.kind = FeatureKind(kind);
    }
    for (Feature &f : fs)
        f.loa = r.u8();
    for (Feature &f : fs)
        f.lastLoa = r.u8();
    for (Feature &f : fs)
        f.flags = r.u8();
    for (Feature &f : fs)
        f.styleClass = r.u8();
    std::int64_t prevTarget = 0;
    for (Feature &f : fs) {
        const std::uint64_t g = r.v();
        const std::int64_t delta = g ? unzigzag(g - 1) : 0;
        if (delta <= -std::int64_t(kMaxFeatures) || delta >= std::int64_t(kMaxFeatures))
            return fail(ErrorCode::BadFormat, "generalizes-to id out of range");
        const std::int64_t target = g ? prevTarget + delta : 0;
        if (target < 0 || target >= std::int64_t(kMaxFeatures) || (g && target == 0))
            return fail(ErrorCode::BadFormat, "generalizes-to id out of range");
        f.generalizesTo = std::uint32_t(target);
        if (g) prevTarget = target;
    }
    for (Feature &f : fs) {
        const std::uint64_t l = r.v();
        if (l > kMaxLandmarkRecords)
            return fail(ErrorCode::BadFormat, "landmark index out of range");
        f.landmarkIndex = l ? std::uint32_t(l - 1) : kNoLandmark;
    }
    std::int64_t px = 0, py = 0;
    constexpr std::int64_t kLimit = std::int64_t(1) << 40;
    for (Feature &f : fs) {
        // Deltas checked before they are added: no overflow, whatever the bytes say.
        const std::int64_t dx = r.z(), dy = r.z();
        if (dx < -2 * kLimit || dx > 2 * kLimit || dy < -2 * kLimit || dy > 2 * kLimit)
            return fail(ErrorCode::BadFormat, "feature bounds out of range");
        px += dx, py += dy;
        const std::uint64_t w = r.v(), h = r.v();
        if (px < -kLimit || px > kLimit || py < -kLimit || py > kLimit ||
            w > std::uint64_t(kLimit) || h > std::uint64_t(kLimit))
            return fail(ErrorCode::BadFormat, "feature bounds out of range");
        f.boundsM = {float(double(px) * kBoundsQuantum), float(double(py) * kBoundsQuantum),
                     float(double(px + std::int64_t(w)) * kBoundsQuantum),
                     float(double(py + std::int64_t(h)) * kBoundsQuantum)};
    }
    for (float Feature::*field : {&Feature::baseM, &Feature::heightM, &Feature::sigmaM})
        for (Feature &f : fs)
            f.*field = float(double(r.z()) * kHeightQuantum);
    std::uint64_t osm = 0; // wraps like the writer's deltas (defined for unsigned)
    for (Feature &f : fs)
        f.osmId = std::int64_t(osm += std::uint64_t(r.z()));
    std::size_t at = 0;
    for (Feature &f : fs) {
        const std::uint64_t n = r.v();
        if (n > strings.size() - at)
            return fail(ErrorCode::BadFormat,
                        "feature " + std::to_string(f.id) + " name lies outside the strings");
        f.name.assign(reinterpret_cast<const char *>(strings.data()) + at, std::size_t(n));
        at += std::size_t(n);
    }
    if (r.failed()) return fail(ErrorCode::Truncated, "feature section ends early");
    if (r.remaining() != 0) return fail(ErrorCode::BadFormat, "feature section has trailing bytes");
    return fs;
}

std::vector<std::uint8_t> encodeFeatureSources(const std::vector<Feature> &fs,
                                               std::uint32_t &count) {
    VarintWriter w;
    std::uint32_t prevId = 0;
    count = 0;
    for (const Feature &f : fs) {
        if (f.source == kFeatureSourceOsm && f.lodTenths == 0 && !f.modelMesh) continue;
        w.v(f.id - prevId), prevId = f.id;
        w.u8(f.source), w.u8(f.lodTenths), w.u8(f.modelMesh ? 1 : 0);
        ++count;
    }
    return std::move(w.bytes());
}

Result<void> decodeFeatureSources(std::span<const std::uint8_t> payload, std::uint32_t count,
                                  std::vector<Feature> &fs) {
    if (count > payload.size() / 4) // each record takes at least 4 bytes
        return fail(ErrorCode::BadFormat, "feature source section shorter than its record count");
    VarintReader r(payload);
    std::uint64_t id = 0;
    auto at = fs.begin();
    for (std::uint32_t i = 0; i < count; ++i) {
        const std::uint64_t delta = r.v();
        if ((i > 0 && delta == 0) || delta >= kMaxFeatures || id + delta >= kMaxFeatures)
            return fail(ErrorCode::BadFormat, "feature source ids must ascend within 1..2^24-1");
        id += delta;
        at = std::lower_bound(at, fs.end(), id,
                              [](const Feature &f, std::uint64_t x) { return f.id < x; });
        if (at == fs.end() || at->id != id)
            return fail(ErrorCode::BadFormat, "feature source names feature " + std::to_string(id) +
                                                  ", which is not in the table");
        const std::uint8_t source = r.u8(), lod = r.u8(), geometry = r.u8();
        if (source >= kFeatureSourceCount || geometry > 1)
            return fail(ErrorCode::BadFormat,
                        "feature " + std::to_string(id) + " has an unknown source");
        at->source = source, at->lodTenths = lod, at->modelMesh = geometry == 1;
    }
    if (r.failed()) return fail(ErrorCode::Truncated, "feature source section ends early");
    if (r.remaining() != 0)
        return fail(ErrorCode::BadFormat, "feature source section has trailing bytes");
    return {};
}

} // namespace loamap::pack

// SPDX-License-Identifier: MIT
// The bytes stage results travel in between ranks of one run (split/Split.h): host order,
// written and read by the same binary on every rank, never stored. Each type a stage sends has
// a write/read pair here or beside the stage; read fails (returns false) on a short buffer.
#pragma once

#include "model/model.h"

#include <cstdint>
#include <cstring>
#include <optional>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

namespace loamap::prep::wire {

class Writer {
  public:
    std::vector<std::uint8_t> &bytes() { return mBytes; }
    template <typename T> void pod(const T &value) {
        static_assert(std::is_trivially_copyable_v<T>);
        const std::size_t at = mBytes.size();
        mBytes.resize(at + sizeof(T));
        std::memcpy(mBytes.data() + at, &value, sizeof(T));
    }
    template <typename T> void pods(const std::vector<T> &values) {
        static_assert(std::is_trivially_copyable_v<T>);
        pod(std::uint64_t(values.size()));
        const std::size_t at = mBytes.size(), n = values.size() * sizeof(T);
        mBytes.resize(at + n);
        if (n) std::memcpy(mBytes.data() + at, values.data(), n);
    }
    void str(const std::string &s) {
        pod(std::uint64_t(s.size()));
        mBytes.insert(mBytes.end(), s.begin(), s.end());
    }

  private:
    std::vector<std::uint8_t> mBytes;
};

class Reader {
  public:
    explicit Reader(std::span<const std::uint8_t> bytes) : mBytes(bytes) {}
    bool ok() const { return mOk; }
    bool done() const { return mPos == mBytes.size(); }
    template <typename T> bool pod(T &value) {
        static_assert(std::is_trivially_copyable_v<T>);
        if (!mOk || mBytes.size() - mPos < sizeof(T)) return mOk = false;
        std::memcpy(&value, mBytes.data() + mPos, sizeof(T));
        mPos += sizeof(T);
        return true;
    }
    template <typename T> bool pods(std::vector<T> &values) {
        std::uint64_t n = 0;
        if (!pod(n) || n > (mBytes.size() - mPos) / sizeof(T)) return mOk = false;
        values.resize(n);
        if (n) std::memcpy(values.data(), mBytes.data() + mPos, n * sizeof(T));
        mPos += n * sizeof(T);
        return true;
    }
    bool str(std::string &s) {
        std::uint64_t n = 0;
        if (!pod(n) || n > mBytes.size() - mPos) return mOk = false;
        s.assign(reinterpret_cast<const char *>(mBytes.data() + mPos), n);
        mPos += n;
        return true;
    }

  private:
    std::span<const std::uint8_t> mBytes;
    std::size_t mPos = 0;
    bool mOk = true;
};

// ---- the geometry every stage shares -----------------------------------------------------

inline void write(Writer &w, const Polygon &p) {
    w.pods(p.outer);
    w.pod(std::uint64_t(p.holes.size()));
    for (const Ring &h : p.holes)
        w.pods(h);
}
inline bool read(Reader &r, Polygon &p) {
    std::uint64_t holes = 0;
    if (!r.pods(p.outer) || !r.pod(holes) || holes > (1u << 30)) return false;
    p.holes.resize(holes);
    for (Ring &h : p.holes)
        if (!r.pods(h)) return false;
    return true;
}
inline void write(Writer &w, const std::vector<Polygon> &ps) {
    w.pod(std::uint64_t(ps.size()));
    for (const Polygon &p : ps)
        write(w, p);
}
inline bool read(Reader &r, std::vector<Polygon> &ps) {
    std::uint64_t n = 0;
    if (!r.pod(n) || n > (1u << 30)) return false;
    ps.resize(n);
    for (Polygon &p : ps)
        if (!read(r, p)) return false;
    return true;
}
/** A building's record (Building::record: no footprint, mesh or name). */
inline void writeRecord(Writer &w, const Building &b) {
    w.pod(b.osmId), w.pod(b.heightM), w.pod(b.baseM), w.pod(b.areaM2), w.pod(b.centroidM);
    w.pod(b.source), w.pod(b.lodTenths);
    w.pod(std::uint8_t(b.tagClass | (b.heightDefaulted << 2) | (b.taggedLandmark << 3) |
                       (b.away << 4) | (b.hasModelMesh() << 5)));
    w.pod(b.boxM()), w.pod(b.footprintVertices());
}
inline bool readRecord(Reader &r, Building &b) {
    std::uint8_t bits = 0;
    std::array<float, 4> box{};
    std::uint32_t vertices = 0;
    if (!r.pod(b.osmId) || !r.pod(b.heightM) || !r.pod(b.baseM) || !r.pod(b.areaM2) ||
        !r.pod(b.centroidM) || !r.pod(b.source) || !r.pod(b.lodTenths) || !r.pod(bits) ||
        !r.pod(box) || !r.pod(vertices))
        return false;
    b.tagClass = bits & 3, b.heightDefaulted = (bits >> 2) & 1;
    b.taggedLandmark = (bits >> 3) & 1, b.away = (bits >> 4) & 1;
    b.setHeldElsewhere(box, vertices, (bits >> 5) & 1);
    return true;
}
/** A stage's error, as it travels inside a result (a data error, not a transport fault). */
inline void write(Writer &w, const Error &e) { w.pod(e.code), w.str(e.message), w.str(e.path); }
inline bool read(Reader &r, Error &e) { return r.pod(e.code) && r.str(e.message) && r.str(e.path); }
inline void write(Writer &w, const std::optional<std::uint32_t> &v) {
    w.pod(std::uint8_t(v ? 1 : 0));
    w.pod(v.value_or(0));
}
inline bool read(Reader &r, std::optional<std::uint32_t> &v) {
    std::uint8_t has = 0;
    std::uint32_t value = 0;
    if (!r.pod(has) || !r.pod(value)) return false;
    v = has ? std::optional<std::uint32_t>(value) : std::nullopt;
    return true;
}

} // namespace loamap::prep::wire

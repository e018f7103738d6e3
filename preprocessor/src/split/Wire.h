// SPDX-License-Identifier: MIT
// The bytes stage results travel in between ranks of one run (split/Split.h): host order,
// written and read by the same binary on every rank, never stored. Each type a stage sends has
// a write/read pair here or beside the stage; read fails (returns false) on a short buffer.
#pragma once

#include "model/model.h"

#include <loamap/pack/Bytes.h>

#include <cstdint>
#include <cstring>
#include <optional>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

namespace loamap::prep::wire {

/** Writes through the pack's byte writer (loamap/pack/Bytes.h): a vector's and a string's
 *  length first, as a 64-bit count. */
class Writer {
  public:
    std::vector<std::uint8_t> &bytes() { return mBytes.bytes(); }
    template <typename T> void pod(const T &value) { mBytes.put(value); }
    template <typename T> void pods(const std::vector<T> &values) {
        static_assert(std::is_trivially_copyable_v<T>);
        pod(std::uint64_t(values.size()));
        mBytes.putBytes(values.data(), values.size() * sizeof(T));
    }
    void str(const std::string &s) {
        pod(std::uint64_t(s.size()));
        mBytes.putBytes(s.data(), s.size());
    }

  private:
    pack::ByteWriter mBytes;
};

/** Reads through the pack's bounds-checked cursor: each read returns false on a short buffer,
 *  and every read after the first that failed. */
class Reader {
  public:
    explicit Reader(std::span<const std::uint8_t> bytes) : mCursor(bytes) {}
    bool ok() const { return mCursor.ok(); }
    bool done() const { return mCursor.ok() && mCursor.remaining() == 0; }
    template <typename T> bool pod(T &value) {
        static_assert(std::is_trivially_copyable_v<T>);
        const T got = mCursor.get<T>();
        if (mCursor.ok()) value = got;
        return mCursor.ok();
    }
    template <typename T> bool pods(std::vector<T> &values) {
        static_assert(std::is_trivially_copyable_v<T>);
        std::uint64_t n = 0;
        if (!pod(n) || n > mCursor.remaining() / sizeof(T)) return fail();
        const auto bytes = mCursor.take(std::size_t(n) * sizeof(T));
        values.resize(std::size_t(n));
        if (n) std::memcpy(values.data(), bytes.data(), bytes.size());
        return true;
    }
    bool str(std::string &s) {
        std::uint64_t n = 0;
        if (!pod(n) || n > mCursor.remaining()) return fail();
        const auto bytes = mCursor.take(std::size_t(n));
        s.assign(reinterpret_cast<const char *>(bytes.data()), bytes.size());
        return true;
    }

  private:
    bool fail() {
        mCursor.take(mCursor.remaining() + 1); // every later read fails too
        return false;
    }
    pack::ByteCursor mCursor;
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
                       (b.away << 4) | (b.hasModelMesh() << 5) | (b.context << 6)));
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
    b.taggedLandmark = (bits >> 3) & 1, b.away = (bits >> 4) & 1, b.context = (bits >> 6) & 1;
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

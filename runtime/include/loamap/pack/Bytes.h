// SPDX-License-Identifier: MIT
// Little-endian byte writer and bounds-checked reader: the pack format's, and the bytes the
// preprocessor's ranks exchange (split/Wire.h).
#pragma once

#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

namespace loamap::pack {

class ByteWriter {
  public:
    std::vector<std::uint8_t> &bytes() { return mBytes; }
    std::size_t size() const { return mBytes.size(); }
    template <typename T> void put(T value) {
        static_assert(std::is_trivially_copyable_v<T>);
        // Little-endian hosts only (x86, ARM): checked in PackFormatTest. resize + memcpy, not
        // insert: GCC 12 warns falsely (stringop-overflow) on an inlined insert into a fresh
        // vector.
        const std::size_t at = mBytes.size();
        mBytes.resize(at + sizeof(T));
        std::memcpy(mBytes.data() + at, &value, sizeof(T));
    }
    void putBytes(const void *data, std::size_t n) {
        if (n == 0) return;
        const std::size_t at = mBytes.size();
        mBytes.resize(at + n);
        std::memcpy(mBytes.data() + at, data, n);
    }
    template <typename T> void patch(std::size_t at, T value) {
        std::memcpy(mBytes.data() + at, &value, sizeof(T));
    }

  private:
    std::vector<std::uint8_t> mBytes;
};

/** Reads fixed-width fields; after the first overrun every read fails and ok() is false. */
class ByteCursor {
  public:
    explicit ByteCursor(std::span<const std::uint8_t> bytes) : mBytes(bytes) {}
    bool ok() const { return mOk; }
    std::size_t remaining() const { return mOk ? mBytes.size() - mPos : 0; }
    std::size_t position() const { return mPos; }
    template <typename T> T get() {
        T value{};
        if (!mOk || mBytes.size() - mPos < sizeof(T)) {
            mOk = false;
            return value;
        }
        std::memcpy(&value, mBytes.data() + mPos, sizeof(T));
        mPos += sizeof(T);
        return value;
    }
    std::span<const std::uint8_t> take(std::size_t n) {
        if (!mOk || mBytes.size() - mPos < n) {
            mOk = false;
            return {};
        }
        auto s = mBytes.subspan(mPos, n);
        mPos += n;
        return s;
    }

  private:
    std::span<const std::uint8_t> mBytes;
    std::size_t mPos = 0;
    bool mOk = true;
};

} // namespace loamap::pack

// SPDX-License-Identifier: MIT
// LEB128 varints and zigzag signs, the integers of the LOAMAP_prisms layout (Format.h): the
// writer appends, the reader is bounded and sticky-fails (every read past the end or of an
// over-long varint sets failed() and returns 0).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace loamap::pack {

inline std::uint64_t zigzag(std::int64_t v) {
    return (std::uint64_t(v) << 1) ^ std::uint64_t(v >> 63);
}
inline std::int64_t unzigzag(std::uint64_t v) {
    return std::int64_t(v >> 1) ^ -std::int64_t(v & 1);
}

class VarintWriter {
  public:
    void v(std::uint64_t x) {
        while (x >= 0x80) {
            mBytes.push_back(std::uint8_t(x | 0x80));
            x >>= 7;
        }
        mBytes.push_back(std::uint8_t(x));
    }
    void z(std::int64_t x) { v(zigzag(x)); }
    void u8(std::uint8_t x) { mBytes.push_back(x); }
    std::vector<std::uint8_t> &bytes() { return mBytes; }

  private:
    std::vector<std::uint8_t> mBytes;
};

class VarintReader {
  public:
    explicit VarintReader(std::span<const std::uint8_t> bytes) : mBytes(bytes) {}
    std::uint64_t v() {
        std::uint64_t x = 0;
        for (int shift = 0; shift < 64; shift += 7) {
            if (mAt >= mBytes.size()) return failWith();
            const std::uint8_t b = mBytes[mAt++];
            x |= std::uint64_t(b & 0x7F) << shift;
            if (!(b & 0x80)) return x;
        }
        return failWith();
    }
    std::int64_t z() { return unzigzag(v()); }
    std::uint8_t u8() { return mAt < mBytes.size() ? mBytes[mAt++] : std::uint8_t(failWith()); }
    std::size_t remaining() const { return mBytes.size() - mAt; }
    bool failed() const { return mFailed; }
    void fail() { mFailed = true; }

  private:
    std::uint64_t failWith() {
        mFailed = true;
        mAt = mBytes.size();
        return 0;
    }
    std::span<const std::uint8_t> mBytes;
    std::size_t mAt = 0;
    bool mFailed = false;
};

} // namespace loamap::pack

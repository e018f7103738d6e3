// SPDX-License-Identifier: MIT
#include <loamap/pack/Deflate.h>

#include <limits>
#include <zlib.h>

namespace loamap::pack {

std::vector<std::uint8_t> deflateBytes(std::span<const std::uint8_t> bytes) {
    uLongf size = compressBound(uLong(bytes.size()));
    std::vector<std::uint8_t> out(size);
    if (compress2(out.data(), &size, bytes.data(), uLong(bytes.size()), Z_BEST_COMPRESSION) != Z_OK)
        return {}; // only on out-of-memory
    out.resize(size);
    return out;
}

Result<std::vector<std::uint8_t>> inflateBytes(std::span<const std::uint8_t> stream,
                                               std::size_t expectedSize) {
    if (stream.size() > std::numeric_limits<uInt>::max() ||
        expectedSize > std::numeric_limits<uInt>::max())
        return fail(ErrorCode::BadFormat, "compressed stream is implausibly large");
    std::vector<std::uint8_t> out(expectedSize);
    z_stream z{};
    if (inflateInit(&z) != Z_OK) return fail(ErrorCode::Internal, "zlib could not start");
    z.next_in = const_cast<Bytef *>(stream.data());
    z.avail_in = uInt(stream.size());
    z.next_out = out.data();
    z.avail_out = uInt(out.size());
    const int rc = inflate(&z, Z_FINISH);
    const bool exact = rc == Z_STREAM_END && z.total_out == expectedSize && z.avail_in == 0;
    inflateEnd(&z);
    if (!exact)
        return fail(ErrorCode::BadFormat, rc == Z_STREAM_END || rc == Z_BUF_ERROR
                                              ? "compressed stream size does not match"
                                              : "compressed stream is corrupt");
    return out;
}

} // namespace loamap::pack

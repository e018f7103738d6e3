// SPDX-License-Identifier: MIT
#include <loamap/pack/Compress.h>

#include <algorithm>
#include <lzma.h>

namespace loamap::pack {

namespace {

constexpr std::uint32_t kMinDictionary = 4096, kMaxDictionary = 8u << 20;

} // namespace

std::uint32_t lzmaDictionaryBytes(std::size_t size) {
    std::uint32_t d = kMinDictionary;
    while (d < size && d < kMaxDictionary)
        d *= 2;
    return d;
}

std::vector<std::uint8_t> compressBytes(std::span<const std::uint8_t> bytes) {
    lzma_options_lzma options;
    if (lzma_lzma_preset(&options, 6)) return {};
    options.pb = 0; // varint columns have no 2- or 4-byte alignment to model
    options.dict_size = lzmaDictionaryBytes(bytes.size());
    const lzma_filter filters[2] = {{LZMA_FILTER_LZMA2, &options}, {LZMA_VLI_UNKNOWN, nullptr}};
    std::vector<std::uint8_t> out(lzma_stream_buffer_bound(bytes.size()));
    std::size_t at = 0;
    if (lzma_raw_buffer_encode(filters, nullptr, bytes.data(), bytes.size(), out.data(), &at,
                               out.size()) != LZMA_OK)
        return {};
    out.resize(at);
    return out;
}

Result<std::vector<std::uint8_t>> decompressBytes(std::span<const std::uint8_t> stream,
                                                  std::size_t expectedSize) {
    lzma_options_lzma options{};
    options.dict_size = lzmaDictionaryBytes(expectedSize);
    const lzma_filter filters[2] = {{LZMA_FILTER_LZMA2, &options}, {LZMA_VLI_UNKNOWN, nullptr}};
    std::vector<std::uint8_t> out(expectedSize);
    std::size_t in = 0, made = 0;
    const lzma_ret rc = lzma_raw_buffer_decode(filters, nullptr, stream.data(), &in, stream.size(),
                                               out.data(), &made, out.size());
    if (rc == LZMA_OK && in == stream.size() && made == expectedSize) return out;
    if (rc == LZMA_MEM_ERROR) return fail(ErrorCode::Internal, "LZMA decoder out of memory");
    return fail(ErrorCode::BadFormat, rc == LZMA_OK || rc == LZMA_BUF_ERROR
                                          ? "compressed stream size does not match"
                                          : "compressed stream is corrupt");
}

} // namespace loamap::pack

// SPDX-License-Identifier: MIT
// Where an open pack's bytes live: owned, memory-mapped, or (streamed) the header and manifest
// owned and the rest behind a ByteSource. Private to pack/: PackReader.cpp and PackSource.cpp.
#pragma once

#include <loamap/pack/PackReader.h>

#include <sys/mman.h>

namespace loamap::pack {

struct PackReader::Storage {
    std::vector<std::uint8_t> owned;
    void *mapped = nullptr; // page-aligned start of the mapping
    std::size_t mappedSize = 0;
    std::size_t offset = 0; // where the pack starts in the mapping
    std::size_t length = 0;
    // A streamed pack: `owned` holds the header and the manifest, the rest is read through
    // `source`; `declared` is the file size its header gives.
    std::shared_ptr<ByteSource> source;
    std::uint64_t declared = 0;

    std::uint64_t size() const { return source ? declared : bytes().size(); }
    std::span<const std::uint8_t> bytes() const {
        if (mapped) return {static_cast<const std::uint8_t *>(mapped) + offset, length};
        return {owned.data(), owned.size()};
    }
    ~Storage() {
        if (mapped) munmap(mapped, mappedSize);
    }
};

} // namespace loamap::pack

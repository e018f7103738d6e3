// SPDX-License-Identifier: MIT
#pragma once

#include <loamap/Result.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace loamap::pack {

/**
 * Where a streamed pack's bytes come from: the app's network or asset store (MapLibre's file
 * source). The runtime has no network code; it asks for byte ranges and checks what comes back
 * (the manifest's and every tile's CRC-32) before using any of it. The tools give one over HTTP
 * range requests with libcurl and a disk cache (tools/common/HttpSource.h).
 *
 * Thread rules: read() and discard() may be called from any thread, several at once; `done`
 * may be called on any thread (the caller's included), exactly once per read.
 */
class ByteSource {
  public:
    using Bytes = Result<std::vector<std::uint8_t>>;
    using Done = std::function<void(Bytes)>;

    virtual ~ByteSource() = default;
    /** For messages: the URL, say. */
    virtual std::string name() const = 0;
    /** Reads `length` bytes at `offset`: `done` gets exactly those bytes or an error (retries,
     *  timeouts and backoff are the source's; every error it gives is final for this read). */
    virtual void read(std::uint64_t offset, std::uint64_t length, Done done) = 0;
    /** The bytes a read of this range gave failed their checksum: any copy the source keeps
     *  of them (a disk cache) is dropped, so that the next read fetches them anew. */
    virtual void discard(std::uint64_t offset, std::uint64_t length) { (void)offset, (void)length; }
};

/** A file read with pread, each read answered at once: a pack that may be replaced or rewritten
 *  under a running renderer (PackStore) is read this way, never memory-mapped. A file cut short
 *  gives a read error, never a SIGBUS; changed bytes fail their CRC. Errors name the file. */
Result<std::shared_ptr<ByteSource>> fileSource(const std::string &path);

} // namespace loamap::pack

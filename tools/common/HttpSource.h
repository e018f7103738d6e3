// SPDX-License-Identifier: MIT
// Packs over HTTP for the tools: a pack::ByteSource that reads byte ranges with libcurl, retries
// with backoff within a bounded time, and keeps what it read in a disk cache. The runtime checks
// every tile's CRC-32 before use and discards a cached copy that fails it.
#pragma once

#include <loamap/pack/ByteSource.h>
#include <loamap/pack/PackReader.h>

#include <memory>
#include <string>

namespace loamap::tools {

struct HttpOptions {
    int attempts = 6;           ///< per read; every error after the last is final
    double attemptTimeoutS = 5; ///< one request: connect, answer and body
    double backoffS = 0.05;     ///< before the 2nd attempt, doubling up to 2 s
    int connections = 4;        ///< reads at once
    std::string cacheDir;       ///< empty: no disk cache
    /** From the environment: LOAMAP_HTTP_ATTEMPTS, LOAMAP_HTTP_TIMEOUT_S, LOAMAP_HTTP_CACHE
     *  (a folder; "off" for none; default $XDG_CACHE_HOME/loamap or ~/.cache/loamap). */
    static HttpOptions fromEnvironment();
};

/** True for an http:// or https:// address. */
bool isUrl(const std::string &pathOrUrl);

/** A byte source over `url` (HTTP range requests). */
std::shared_ptr<pack::ByteSource> httpSource(const std::string &url, const HttpOptions &options);

/** The pack at a path or a URL: a file is memory-mapped, a URL is streamed (the manifest now,
 *  tiles as frames need them). */
Result<std::shared_ptr<const pack::PackReader>> openPack(const std::string &pathOrUrl);

} // namespace loamap::tools

// SPDX-License-Identifier: MIT
#pragma once

#include <loamap/Result.h>

#include <cstdint>
#include <span>
#include <string>

namespace loamap {

/**
 * Writes `bytes` to `path` through `path.tmp` and a rename, so a failure (disk full, killed
 * process) never leaves half a file under `path`. Errors name the file.
 */
Result<void> writeFileAtomically(const std::string &path, std::span<const std::uint8_t> bytes);

/** The whole of a text file of at most `maxBytes`; errors name the file and say what it is
 *  (`what`: "the script", "the trace", ...). */
Result<std::string> readTextFile(const std::string &path, const char *what,
                                 std::size_t maxBytes = std::size_t(64) << 20);

} // namespace loamap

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

} // namespace loamap

// SPDX-License-Identifier: MIT
// Validation of MapOptions: the one place (MapRenderer::setOptions calls it; the CLI and the
// C API forward what they parse and report this message).
#pragma once

#include <loamap/MapOptions.h>
#include <loamap/Result.h>

#include <cstddef>

namespace loamap {

/** Ok, or InvalidArgument naming the option group and the accepted values. */
Result<void> validateOptions(const MapOptions &options, std::size_t loaCount,
                             std::size_t landmarkCount);

} // namespace loamap

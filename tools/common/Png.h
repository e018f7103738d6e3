// SPDX-License-Identifier: MIT
// PNG reading and writing for tools and tests (stb, from Debian's libstb-dev).
#pragma once

#include <loamap/Result.h>

#include <cstdint>
#include <string>
#include <vector>

namespace loamap::tools {

/** An 8-bit RGBA image, rows top-down. */
struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba; ///< width*height*4 bytes

    const std::uint8_t *pixel(int x, int y) const {
        return rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4;
    }
};

/** Writes `image` as PNG to `path` through a temp file and a rename (no half-written file). */
Result<void> writePng(const std::string &path, const Image &image);

/** Reads an 8-bit PNG as RGBA. */
Result<Image> readPng(const std::string &path);

} // namespace loamap::tools

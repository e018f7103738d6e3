// SPDX-License-Identifier: MIT
#include "Png.h"

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include <cstdio>
#include <filesystem>
#include <system_error>

namespace loamap::tools {

Result<void> writePng(const std::string& path, const Image& image) {
    if (image.width <= 0 || image.height <= 0 ||
        image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4)
        return fail(ErrorCode::InvalidArgument, "image has inconsistent size", path);
    const std::string tmp = path + ".tmp";
    if (!stbi_write_png(tmp.c_str(), image.width, image.height, 4, image.rgba.data(),
                        image.width * 4)) {
        std::remove(tmp.c_str());
        return fail(ErrorCode::Io, "cannot write PNG", path);
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
        std::remove(tmp.c_str());
        return fail(ErrorCode::Io, "cannot rename temp file: " + ec.message(), path);
    }
    return {};
}

Result<Image> readPng(const std::string& path) {
    int w = 0, h = 0, n = 0;
    stbi_uc* data = stbi_load(path.c_str(), &w, &h, &n, 4);
    if (!data) return fail(ErrorCode::Io, std::string("cannot read PNG: ") + stbi_failure_reason(), path);
    Image img;
    img.width = w;
    img.height = h;
    img.rgba.assign(data, data + static_cast<std::size_t>(w) * h * 4);
    stbi_image_free(data);
    return img;
}

} // namespace loamap::tools

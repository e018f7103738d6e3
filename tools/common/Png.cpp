// SPDX-License-Identifier: MIT
#include "Png.h"

#include <loamap/FileIo.h>

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

namespace loamap::tools {

Result<void> writePng(const std::string &path, const Image &image) {
    if (image.width <= 0 || image.height <= 0 ||
        image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4)
        return fail(ErrorCode::InvalidArgument, "image has inconsistent size", path);
    std::vector<std::uint8_t> png;
    auto append = [](void *ctx, void *data, int size) {
        auto *out = static_cast<std::vector<std::uint8_t> *>(ctx);
        out->insert(out->end(), static_cast<std::uint8_t *>(data),
                    static_cast<std::uint8_t *>(data) + size);
    };
    if (!stbi_write_png_to_func(append, &png, image.width, image.height, 4, image.rgba.data(),
                                image.width * 4))
        return fail(ErrorCode::Io, "cannot encode PNG", path);
    return writeFileAtomically(path, png);
}

Result<Image> readPng(const std::string &path) {
    int w = 0, h = 0, n = 0;
    stbi_uc *data = stbi_load(path.c_str(), &w, &h, &n, 4);
    if (!data)
        return fail(ErrorCode::Io, std::string("cannot read PNG: ") + stbi_failure_reason(), path);
    Image img;
    img.width = w;
    img.height = h;
    img.rgba.assign(data, data + static_cast<std::size_t>(w) * h * 4);
    stbi_image_free(data);
    return img;
}

} // namespace loamap::tools

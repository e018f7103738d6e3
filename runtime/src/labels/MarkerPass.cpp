// SPDX-License-Identifier: MIT
#include "MarkerPass.h"

#include "gl/Draw.h"
#include "gl/Interface.h"

#include <algorithm>
#include <cstring>
#include <map>
#include <string_view>

namespace loamap {

void MarkerPass::setMarkers(std::span<const Marker> markers) {
    mUv.clear();
    // Distinct images, tallest first on 2048-wide shelves.
    std::map<std::string_view, std::vector<const Marker *>> distinct;
    for (const Marker &m : markers)
        if (m.width > 0 && m.height > 0)
            distinct[std::string_view(reinterpret_cast<const char *>(m.rgba.data()), m.rgba.size())]
                .push_back(&m);
    std::vector<const std::vector<const Marker *> *> order;
    for (const auto &[bytes, users] : distinct)
        order.push_back(&users);
    std::stable_sort(order.begin(), order.end(),
                     [](auto *a, auto *b) { return a->front()->height > b->front()->height; });
    constexpr int kWidth = 2048, kPad = 1, kMaxHeight = 4096;
    std::vector<std::array<int, 2>> at(order.size());
    int x = 0, y = 0, shelf = 0;
    for (std::size_t i = 0; i < order.size(); ++i) {
        const Marker &m = *order[i]->front();
        if (x + m.width + kPad > kWidth) x = 0, y += shelf + kPad, shelf = 0;
        at[i] = {x, y};
        x += m.width + kPad, shelf = std::max(shelf, m.height);
    }
    const int height = std::min(kMaxHeight, std::max(4, y + shelf));
    std::vector<std::uint8_t> pixels(std::size_t(kWidth) * std::size_t(height) * 4, 0);
    for (std::size_t i = 0; i < order.size(); ++i) {
        const Marker &m = *order[i]->front();
        if (at[i][1] + m.height > height) continue; // beyond the atlas: not drawn
        for (int r = 0; r < m.height; ++r)
            std::memcpy(pixels.data() + (std::size_t(at[i][1] + r) * kWidth + at[i][0]) * 4,
                        m.rgba.data() + std::size_t(r) * std::size_t(m.width) * 4,
                        std::size_t(m.width) * 4);
        const std::array<float, 4> uv{float(at[i][0]) / kWidth, float(at[i][1]) / float(height),
                                      float(at[i][0] + m.width) / kWidth,
                                      float(at[i][1] + m.height) / float(height)};
        for (const Marker *user : *order[i])
            mUv[user->id] = uv;
    }
    mPixels = order.empty() ? std::vector<std::uint8_t>() : std::move(pixels);
    mWidth = kWidth, mHeight = height;
    mUploaded = false;
}

void MarkerPass::forgetGl() {
    mTexture = gl::Texture(gl::NoCreate);
    mMesh = gl::Mesh{};
    mUv.clear(); // no pixels kept: nothing is drawn until setMarkers
    mPixels = {}, mUploaded = true;
}

std::uint64_t MarkerPass::draw(const gl::Program &program, std::span<const PlacedImage> images,
                               int width, int height) {
    if (mUv.empty() || images.empty()) return 0;
    std::vector<float> vertices;
    std::vector<std::uint32_t> indices;
    for (const PlacedImage &im : images) {
        auto it = mUv.find(im.marker);
        if (it == mUv.end()) continue;
        const auto &r = im.rectPx;
        const auto &uv = it->second;
        const auto base = std::uint32_t(vertices.size() / 5);
        vertices.insert(vertices.end(),
                        {r[0],       r[1],  uv[0],      uv[1], im.opacity, r[2],      r[1],
                         uv[2],      uv[1], im.opacity, r[2],  r[3],       uv[2],     uv[3],
                         im.opacity, r[0],  r[3],       uv[0], uv[3],      im.opacity});
        indices.insert(indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
    if (indices.empty()) return 0;
    if (!mUploaded) { // the atlas of the last setMarkers (the CPU copy is not kept)
        mTexture = gl::Texture();
        gl::Texture::setTightUnpacking();
        mTexture.image2D(GL_RGBA8, mWidth, mHeight, GL_RGBA, GL_UNSIGNED_BYTE, mPixels.data());
        mTexture.setFilter(GL_LINEAR, GL_LINEAR);
        mTexture.setWrap(GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
        mPixels = {}, mUploaded = true;
    }
    constexpr gl::VertexAttribute layout[] = {{gl::kAttrPosition, 2, GL_FLOAT, 0},
                                              {gl::kAttrNormal, 2, GL_FLOAT, 2 * sizeof(float)},
                                              {gl::kAttrColor, 1, GL_FLOAT, 4 * sizeof(float)}};
    mMesh.upload(vertices.data(), vertices.size() * sizeof(float), 5 * sizeof(float), layout,
                 indices, GL_STREAM_DRAW);
    program.use();
    program.set("u_viewportPx", glm::vec2(float(width), float(height)));
    program.setTexture("u_image", mTexture, LOAMAP_TEX_FEATURES);
    gl::setPassState(gl::PassState::Overlay2D);
    gl::drawTriangles(mMesh.vao, mMesh.indexCount);
    gl::setPassState(gl::PassState::Opaque);
    return std::uint64_t(mMesh.indexCount / 3);
}

} // namespace loamap

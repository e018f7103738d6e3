// SPDX-License-Identifier: MIT
#include "Hud.h"

#include <loamap/testing/PixelOverlay.h>

#include <glm/glm.hpp>

#include <cstring>
#include <vector>

// stb_easy_font is a header with static functions: no separate implementation unit.
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#endif
#include <stb/stb_easy_font.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace loamap::view {

Hud::Hud(std::unique_ptr<testing::PixelOverlay> overlay) : mOverlay(std::move(overlay)) {}
Hud::~Hud() = default;

Result<std::unique_ptr<Hud>> Hud::create() {
    auto overlay = testing::PixelOverlay::create();
    if (!overlay) return tl::unexpected(overlay.error());
    return std::unique_ptr<Hud>(new Hud(std::move(*overlay)));
}

void Hud::draw(const std::string &text, int width, int height, float scale) {
    if (text.empty()) return;
    // stb_easy_font: 4 vertices (x, y, z, rgba8) per quad; two triangles each, in pixels.
    std::vector<char> quads(text.size() * 300 + 1024);
    // stb_easy_font indexes its table by byte - 32 unchecked: only printable ASCII may reach it.
    // Each other UTF-8 code point becomes one '?' (continuation bytes are dropped).
    std::vector<char> mutableText;
    for (char ch : text) {
        const auto u = static_cast<unsigned char>(ch);
        if (ch == '\n' || (u >= 32 && u < 127))
            mutableText.push_back(ch);
        else if (u < 0x80 || u >= 0xC0)
            mutableText.push_back('?');
    }
    mutableText.push_back('\0');
    const int n = stb_easy_font_print(0.0f, 0.0f, mutableText.data(), nullptr, quads.data(),
                                      int(quads.size()));
    const float margin = 6.0f * scale;
    const float w = float(stb_easy_font_width(mutableText.data())) * scale + 2.0f * margin;
    const float h = float(stb_easy_font_height(mutableText.data())) * scale + 2.0f * margin;
    const testing::PixelOverlay::Run panel{{0, 0, w, 0, w, h, 0, 0, w, h, 0, h},
                                           glm::vec4(0.05f, 0.07f, 0.1f, 0.72f)};
    testing::PixelOverlay::Run glyphs{{}, glm::vec4(1.0f)};
    for (int q = 0; q < n; ++q) {
        float v[4][2];
        for (int k = 0; k < 4; ++k) {
            float xyz[3];
            std::memcpy(xyz, quads.data() + (q * 4 + k) * 16, sizeof xyz);
            v[k][0] = margin + xyz[0] * scale;
            v[k][1] = margin + xyz[1] * scale;
        }
        for (int k : {0, 1, 2, 0, 2, 3})
            glyphs.xyPx.insert(glyphs.xyPx.end(), {v[k][0], v[k][1]});
    }
    const testing::PixelOverlay::Run runs[] = {panel, glyphs};
    mOverlay->draw(runs, width, height);
}

} // namespace loamap::view

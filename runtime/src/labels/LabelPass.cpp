// SPDX-License-Identifier: MIT
#include "LabelPass.h"

#include "gl/Draw.h"
#include "gl/Interface.h"

#include <cmath>

namespace loamap {

GlyphQuads glyphQuads(std::span<const PlacedGlyph> glyphs, const pack::GlyphAtlas &a) {
    GlyphQuads q;
    for (const PlacedGlyph &g : glyphs) {
        if (g.glyph >= a.glyphs.size()) continue;
        const pack::GlyphInfo &gi = a.glyphs[g.glyph];
        if (gi.width == 0 || gi.height == 0) continue;
        const float hw = 0.5f * gi.width * g.scale, hh = 0.5f * gi.height * g.scale;
        const float c = std::cos(g.angleRad), s = std::sin(g.angleRad);
        const glm::vec2 ax(c, s), ay(-s, c); // screen x along the glyph, y down across it
        const float u0 = float(gi.x) / a.width, u1 = float(gi.x + gi.width) / a.width;
        const float v0 = float(gi.y) / a.height, v1 = float(gi.y + gi.height) / a.height;
        const auto base = std::uint32_t(q.vertices.size() / 5);
        const glm::vec2 corners[4] = {
            g.centrePx - ax * hw - ay * hh, g.centrePx + ax * hw - ay * hh,
            g.centrePx + ax * hw + ay * hh, g.centrePx - ax * hw + ay * hh};
        const float uv[4][2] = {{u0, v0}, {u1, v0}, {u1, v1}, {u0, v1}}; // atlas row 0 = top
        for (int k = 0; k < 4; ++k)
            q.vertices.insert(q.vertices.end(),
                              {corners[k].x, corners[k].y, uv[k][0], uv[k][1], g.opacity});
        q.indices.insert(q.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
    return q;
}

LabelPass::LabelPass(const pack::GlyphAtlas &atlas) : mAtlas(atlas) {
    if (atlas.empty()) return;
    mTexture = gl::Texture();
    gl::Texture::setTightUnpacking();
    mTexture.image2D(GL_R8, GLsizei(atlas.width), GLsizei(atlas.height), GL_RED, GL_UNSIGNED_BYTE,
                     atlas.pixels.data());
    mTexture.setFilter(GL_LINEAR, GL_LINEAR);
    mTexture.setWrap(GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
}

std::uint64_t LabelPass::draw(const gl::Program &program, std::span<const PlacedGlyph> glyphs,
                              int width, int height, const LabelOptions &o) {
    if (mAtlas.empty() || glyphs.empty()) return 0;
    const GlyphQuads q = glyphQuads(glyphs, mAtlas);
    if (q.indices.empty()) return 0;
    constexpr gl::VertexAttribute layout[] = {{gl::kAttrPosition, 2, GL_FLOAT, 0},
                                              {gl::kAttrNormal, 2, GL_FLOAT, 2 * sizeof(float)},
                                              {gl::kAttrColor, 1, GL_FLOAT, 4 * sizeof(float)}};
    mMesh.upload(q.vertices.data(), q.vertices.size() * sizeof(float), 5 * sizeof(float), layout,
                 q.indices, GL_STREAM_DRAW);
    program.use();
    program.set("u_viewportPx", glm::vec2(float(width), float(height)));
    program.set("u_fill", o.fill);
    program.set("u_halo", o.halo);
    const float dpr = std::max(o.devicePixelRatio, 0.1f);
    program.set("u_haloPx", o.haloPx * dpr);
    // A texel step of 1/255 is spread / 127.5 atlas px; times the glyph scale in screen px.
    const float scale = o.sizePx * dpr / std::max(mAtlas.emPx, 1.0f);
    program.set("u_pxPerUnit", 2.0f * mAtlas.spreadPx * scale);
    program.setTexture("u_atlas", mTexture, LOAMAP_TEX_FEATURES);
    gl::setPassState(gl::PassState::Overlay2D);
    gl::drawTriangles(mMesh.vao, mMesh.indexCount);
    gl::setPassState(gl::PassState::Opaque);
    return std::uint64_t(mMesh.indexCount / 3);
}

} // namespace loamap

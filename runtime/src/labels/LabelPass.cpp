// SPDX-License-Identifier: MIT
#include "LabelPass.h"

#include "gl/Draw.h"
#include "gl/Interface.h"

#include <cmath>
#include <cstring>

namespace loamap {

namespace {

std::uint32_t rgba8(const glm::vec4 &c) {
    const glm::vec4 v = glm::clamp(c, 0.0f, 1.0f) * 255.0f + 0.5f;
    return std::uint32_t(v.r) | std::uint32_t(v.g) << 8 | std::uint32_t(v.b) << 16 |
           std::uint32_t(v.a) << 24;
}

float asFloat(std::uint32_t bits) {
    float f = 0.0f;
    std::memcpy(&f, &bits, sizeof f);
    return f;
}

} // namespace

std::array<std::uint32_t, 2> glyphColours(std::uint8_t style, const LabelOptions &o) {
    if (style == kGlyphPoiText) return {rgba8(o.poiFill), rgba8(o.poiHalo)};
    if (style >= kGlyphIcon && std::size_t(style - kGlyphIcon) < o.iconColours.size())
        return {rgba8(o.iconColours[style - kGlyphIcon]), rgba8(o.poiHalo)};
    if (style == kGlyphAttribution) {
        glm::vec4 fill = o.fill;
        fill.a *= 0.85f; // quieter than the map's own names
        return {rgba8(fill), rgba8(o.halo)};
    }
    return {rgba8(o.fill), rgba8(o.halo)};
}

GlyphQuads glyphQuads(std::span<const PlacedGlyph> glyphs, const pack::GlyphAtlas &a,
                      const LabelOptions &o) {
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
        const auto base = std::uint32_t(q.vertices.size() / kGlyphVertexFloats);
        const auto colours = glyphColours(g.style, o);
        // A texel step of 1/255 is spread / 127.5 atlas px; times the glyph scale in screen px.
        const float pxPerUnit = 2.0f * a.spreadPx * g.scale;
        const glm::vec2 corners[4] = {
            g.centrePx - ax * hw - ay * hh, g.centrePx + ax * hw - ay * hh,
            g.centrePx + ax * hw + ay * hh, g.centrePx - ax * hw + ay * hh};
        const float uv[4][2] = {{u0, v0}, {u1, v0}, {u1, v1}, {u0, v1}}; // atlas row 0 = top
        for (int k = 0; k < 4; ++k)
            q.vertices.insert(q.vertices.end(),
                              {corners[k].x, corners[k].y, uv[k][0], uv[k][1], g.opacity, pxPerUnit,
                               asFloat(colours[0]), asFloat(colours[1])});
        q.indices.insert(q.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
    return q;
}

LabelPass::LabelPass(const pack::GlyphAtlas &atlas) : mAtlas(atlas) {}

std::uint64_t LabelPass::draw(const gl::Program &program, std::span<const PlacedGlyph> glyphs,
                              int width, int height, const LabelOptions &o) {
    if (mAtlas.empty() || glyphs.empty()) return 0;
    const GlyphQuads q = glyphQuads(glyphs, mAtlas, o);
    if (q.indices.empty()) return 0;
    if (!mTexture) { // first use, or the context was lost
        mTexture = gl::Texture();
        gl::Texture::setTightUnpacking();
        mTexture.image2D(GL_R8, GLsizei(mAtlas.width), GLsizei(mAtlas.height), GL_RED,
                         GL_UNSIGNED_BYTE, mAtlas.pixels.data());
        mTexture.setFilter(GL_LINEAR, GL_LINEAR);
        mTexture.setWrap(GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
    }
    constexpr std::size_t f = sizeof(float);
    constexpr gl::VertexAttribute layout[] = {
        {gl::kAttrPosition, 2, GL_FLOAT, 0},
        {gl::kAttrNormal, 2, GL_FLOAT, 2 * f},
        {gl::kAttrColor, 2, GL_FLOAT, 4 * f},
        {gl::kAttrFeature, 4, GL_UNSIGNED_BYTE, 6 * f, gl::VertexRead::Normalized},
        {gl::kAttrQuantized, 4, GL_UNSIGNED_BYTE, 7 * f, gl::VertexRead::Normalized}};
    mMesh.upload(q.vertices.data(), q.vertices.size() * f, kGlyphVertexFloats * f, layout,
                 q.indices, GL_STREAM_DRAW);
    program.use();
    program.set("u_viewportPx", glm::vec2(float(width), float(height)));
    const float dpr = std::max(o.devicePixelRatio, 0.1f);
    program.set("u_haloPx", o.haloPx * dpr);
    program.setTexture("u_atlas", mTexture, LOAMAP_TEX_FEATURES);
    gl::setPassState(gl::PassState::Overlay2D);
    gl::drawTriangles(mMesh.vao, mMesh.indexCount);
    gl::setPassState(gl::PassState::Opaque);
    return std::uint64_t(mMesh.indexCount / 3);
}

} // namespace loamap

// SPDX-License-Identifier: MIT
// Draws placed labels: the glyph atlas uploaded once, the frame's glyph quads in
// one dynamic buffer, one draw for fill and halo, over the whole scene without depth.
#pragma once

#include "gl/Objects.h"
#include "labels/LabelPlacer.h"

#include <loamap/MapOptions.h>
#include <loamap/pack/Manifest.h>

namespace loamap {

/** The quads of `glyphs`: 4 vertices (x, y px, u, v, opacity) each, 6 indices. */
struct GlyphQuads {
    std::vector<float> vertices;
    std::vector<std::uint32_t> indices;
};
GlyphQuads glyphQuads(std::span<const PlacedGlyph> glyphs, const pack::GlyphAtlas &atlas);

class LabelPass {
  public:
    /** Uploads the atlas (needs a current GL context); an empty atlas draws nothing. */
    explicit LabelPass(const pack::GlyphAtlas &atlas);
    /** Returns the triangles drawn. */
    std::uint64_t draw(const gl::Program &program, std::span<const PlacedGlyph> glyphs, int width,
                       int height, const LabelOptions &options);

  private:
    const pack::GlyphAtlas &mAtlas;
    gl::Texture mTexture{gl::NoCreate};
    gl::Mesh mMesh;
};

} // namespace loamap

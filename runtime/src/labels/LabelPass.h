// SPDX-License-Identifier: MIT
// Draws placed labels: the glyph atlas uploaded once, the frame's glyph quads in
// one dynamic buffer, one draw for fill and halo, over the whole scene without depth.
#pragma once

#include "gl/Objects.h"
#include "labels/LabelPlacer.h"

#include <loamap/MapOptions.h>
#include <loamap/pack/Manifest.h>

namespace loamap {

/** The quads of `glyphs`: 4 vertices each (x, y px, u, v, opacity, screen px per SDF unit,
 *  then the fill and halo RGBA8 as the bits of two floats), 6 indices. */
struct GlyphQuads {
    std::vector<float> vertices;
    std::vector<std::uint32_t> indices;
};
inline constexpr std::size_t kGlyphVertexFloats = 8;
GlyphQuads glyphQuads(std::span<const PlacedGlyph> glyphs, const pack::GlyphAtlas &atlas,
                      const LabelOptions &options);
/** A glyph style's fill and halo (PlacedGlyph::style) as RGBA8, red in the low byte. */
std::array<std::uint32_t, 2> glyphColours(std::uint8_t style, const LabelOptions &options);

class LabelPass {
  public:
    /** Keeps the atlas; the first draw uploads it (no GL here). An empty atlas draws
     *  nothing. */
    explicit LabelPass(const pack::GlyphAtlas &atlas);
    /** Forgets the GL objects (inside a gl::ContextLostScope); the next draw makes them. */
    void forgetGl() { mTexture = gl::Texture(gl::NoCreate), mMesh = gl::Mesh{}; }
    /** Returns the triangles drawn. */
    std::uint64_t draw(const gl::Program &program, std::span<const PlacedGlyph> glyphs, int width,
                       int height, const LabelOptions &options);

  private:
    const pack::GlyphAtlas &mAtlas;
    gl::Texture mTexture{gl::NoCreate};
    gl::Mesh mMesh;
};

} // namespace loamap

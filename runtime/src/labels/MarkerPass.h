// SPDX-License-Identifier: MIT
// Draws the app's marker images: their distinct images packed into one RGBA atlas (rebuilt
// when the markers change), the frame's placed images as quads in one dynamic buffer, over the
// scene without depth, below the label glyphs.
#pragma once

#include "gl/Objects.h"
#include "labels/LabelPlacer.h"

#include <loamap/MapContent.h>

#include <span>
#include <unordered_map>

namespace loamap {

class MarkerPass {
  public:
    /** Packs the markers' images (identical images once); the next draw uploads the atlas
     *  (no GL here). */
    void setMarkers(std::span<const Marker> markers);
    /** Forgets the GL objects (inside a gl::ContextLostScope); setMarkers again refills. */
    void forgetGl();
    /** Returns the triangles drawn. */
    std::uint64_t draw(const gl::Program &program, std::span<const PlacedImage> images, int width,
                       int height);

  private:
    gl::Texture mTexture{gl::NoCreate};
    int mWidth = 0, mHeight = 0;
    std::vector<std::uint8_t> mPixels; // the atlas until the next draw uploads it
    bool mUploaded = true;
    std::unordered_map<std::uint32_t, std::array<float, 4>> mUv; // by marker id: u0 v0 u1 v1
    gl::Mesh mMesh;
};

} // namespace loamap

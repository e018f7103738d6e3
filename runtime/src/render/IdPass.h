// SPDX-License-Identifier: MIT
// The id pass target for picking: an RGBA8 + depth framebuffer of the view's size; RGB = the
// 24-bit feature id (R high byte), 0 = nothing.
#pragma once

#include "gl/Objects.h"

#include <cstdint>
#include <vector>

namespace loamap {

class IdPass {
  public:
    /** Binds the target (resized to `width` x `height`) and clears it to id 0; returns the
     *  framebuffer that was bound, for end(). */
    GLuint begin(int width, int height);
    void end(GLuint previous);
    /** Id at pixel (x right, y down from the top) of the last pass. */
    std::uint32_t idAt(int x, int y) const;
    /** The pack (its place among the frame's, 0 the first) and id there. */
    std::pair<std::uint32_t, std::uint32_t> packIdAt(int x, int y) const;
    /** The whole buffer, RGBA8 rows top-down. */
    std::vector<std::uint8_t> readAll() const;

  private:
    gl::Framebuffer mFbo{gl::NoCreate};
    gl::Renderbuffer mColor{gl::NoCreate};
    gl::Renderbuffer mDepth{gl::NoCreate};
    int mWidth = 0, mHeight = 0;
};

/** Decodes an id-buffer pixel. */
/** Which of the frame's packs drew the pixel (0: the first), from the id target's alpha. */
inline std::uint32_t decodePack(const std::uint8_t *rgba) { return 255u - rgba[3]; }
inline std::uint32_t decodeId(const std::uint8_t *rgba) {
    return (std::uint32_t(rgba[0]) << 16) | (std::uint32_t(rgba[1]) << 8) | rgba[2];
}

} // namespace loamap

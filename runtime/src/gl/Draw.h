// SPDX-License-Identifier: MIT
// Small GL helpers for draws, pipeline state and readback, so that no code outside gl/ calls
// GL directly (STYLE.md section 5).
#pragma once

#include "Objects.h"
#include "UniformBlocks.h"

#include <cstdint>
#include <vector>

namespace loamap::gl {

/** Draws `indexCount` 32-bit indexed triangles from `vao`; unbinds it afterwards. */
void drawTriangles(const VertexArray &vao, GLsizei indexCount);

/** Draws indices [firstIndex, firstIndex + indexCount) of the bound VAO as triangles. */
void drawBoundRange(GLsizei indexCount, std::size_t firstIndex);
void unbindVertexArray();
/** Draws the index ranges (first, count) of `vao`'s 32-bit indexed triangles, in order. */
template <typename Range>
void drawTriangleRanges(const VertexArray &vao, const std::vector<Range> &ranges) {
    vao.bind();
    for (const Range &r : ranges)
        drawBoundRange(GLsizei(r.count), std::size_t(r.first));
    unbindVertexArray();
}

/** Draws vertices [first, first + count) of `vao` as triangles, without indices. */
void drawArrays(const VertexArray &vao, GLint first, GLsizei count);

/** Draws one full-screen triangle (vertex ids 0..2, no attributes) with `vao` bound. */
void drawFullScreenTriangle(const VertexArray &vao);

/** Sets a constant value for an attribute that the bound VAO does not provide. */
void constantAttribute(GLuint location, float x);
void constantAttribute(GLuint location, float x, float y, float z);

/** Pipeline state for the passes loamap draws. */
enum class PassState {
    Opaque,      ///< depth test and writes, back faces culled, no blending
    Translucent, ///< depth test without writes, straight alpha blending, back faces culled
    TwoSided,    ///< as Opaque, no face culling (terrain skirts and walls)
    Background,  ///< no depth test or writes, no blending (the sky behind everything)
    /** Overlays (the route): blended, two-sided, no depth writes; drawn where they are in
     *  front (depth <=), then where something stands in front of them (depth >). */
    OverlayInFront,
    OverlayBehind,
    Overlay2D, ///< screen-space overlays (labels): blended, no depth test or writes, two-sided
    /** Shadow casters: depth test and writes, two-sided, the depth pushed back by the
     *  surface's slope (no self-shadowing stripes). */
    ShadowCaster,
};
void setPassState(PassState state);

/** The viewport, to restore after an internal pass. */
struct Viewport {
    GLint x = 0, y = 0, width = 0, height = 0;
};
Viewport currentViewport();
void setViewport(const Viewport &viewport);
/** Blending, depth and culling off: a pass that writes every fragment it covers. */
void setPlainWriteState();

/** The framebuffer bound now (the app's, say), to restore after an internal pass. */
GLuint boundFramebuffer();
void bindFramebuffer(GLuint id);

/** Waits until every GL command issued has finished (frame timing). */
void finish();
/** The bound framebuffer's `width` x `height` RGBA8 pixels, rows top-down (window shots). */
std::vector<std::uint8_t> readBoundTopDown(int width, int height);

/** Reads `width` x `height` RGBA8 pixels at (x, y) (GL's bottom-up rows) from `fbo`. */
std::vector<std::uint8_t> readPixels(const Framebuffer &fbo, int x, int y, int width, int height);

/** Owns the shared uniform blocks (frame, LOA, bend, landmarks): each is uploaded only when its
 *  bytes change and is bound to its binding point for every program. */
class UniformBlocks {
  public:
    UniformBlocks();
    /** No buffers: for a context that is lost (assign a made one once it is back). */
    explicit UniformBlocks(NoCreateT) noexcept
        : mBuffers{Buffer(NoCreate), Buffer(NoCreate), Buffer(NoCreate), Buffer(NoCreate),
                   Buffer(NoCreate)} {}
    void setFrame(const FrameBlock &block) { upload(0, &block, sizeof block); }
    void setLoa(const LoaBlock &block) { upload(1, &block, sizeof block); }
    void setBend(const BendBlock &block) { upload(2, &block, sizeof block); }
    void setLandmarks(const LandmarkBlock &block) { upload(3, &block, sizeof block); }
    void setLenses(const LensBlock &block) { upload(4, &block, sizeof block); }
    /** Binds every block's buffer to its binding point. */
    void bind() const;
    /** Binds every block of `program` that it declares to the shared binding points. */
    static Result<void> attach(const Program &program);

  private:
    void upload(std::size_t slot, const void *data, std::size_t bytes);
    Buffer mBuffers[5]{Buffer(GL_UNIFORM_BUFFER), Buffer(GL_UNIFORM_BUFFER),
                       Buffer(GL_UNIFORM_BUFFER), Buffer(GL_UNIFORM_BUFFER),
                       Buffer(GL_UNIFORM_BUFFER)};
    std::vector<std::uint8_t> mLast[5];
};

} // namespace loamap::gl

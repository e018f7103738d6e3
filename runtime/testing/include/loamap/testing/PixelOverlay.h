// SPDX-License-Identifier: MIT
// Flat-coloured triangles in window pixels, blended over the bound framebuffer without depth:
// what the viewer's heads-up text (tools/loamap-view/Hud.cpp) draws its panel and glyph quads
// with. One small GLES 3.0 program through the runtime's gl/ objects. Part of loamap_testing.
#pragma once

#include <loamap/Result.h>

#include <glm/glm.hpp>

#include <memory>
#include <span>
#include <vector>

namespace loamap::testing {

class PixelOverlay {
  public:
    /** Triangles in one colour: (x, y) pairs in window pixels (x right, y down), three
     *  vertices per triangle. */
    struct Run {
        std::vector<float> xyPx;
        glm::vec4 colour{1.0f};
    };

    /** Compiles the program (needs a current GL ES 3 context). */
    static Result<std::unique_ptr<PixelOverlay>> create();
    ~PixelOverlay();
    PixelOverlay(const PixelOverlay &) = delete;
    PixelOverlay &operator=(const PixelOverlay &) = delete;

    /** Draws `runs` in order over the `width` x `height` viewport, then restores the opaque
     *  pass state. */
    void draw(std::span<const Run> runs, int width, int height);

  private:
    struct Gl; ///< the program and buffers (runtime/src/gl objects)
    explicit PixelOverlay(std::unique_ptr<Gl> gl);
    std::unique_ptr<Gl> mGl;
};

} // namespace loamap::testing

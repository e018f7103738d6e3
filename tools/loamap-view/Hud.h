// SPDX-License-Identifier: MIT
// The viewer's heads-up text (--hud): a few lines in the top-left corner on a dark panel,
// drawn with stb_easy_font's quads (Debian libstb-dev) through loamap_testing's PixelOverlay
// (the runtime's gl/ objects, like every other draw). A tool feature only: map labels come
// shaped from the pack, never through this.
#pragma once

#include <loamap/Result.h>
#include <loamap/testing/PixelOverlay.h>

#include <memory>
#include <string>

namespace loamap::view {

class Hud {
  public:
    static Result<std::unique_ptr<Hud>> create();
    ~Hud();
    Hud(const Hud &) = delete;
    Hud &operator=(const Hud &) = delete;
    /** Draws `text` (UTF-8, '\n' separates lines; characters outside printable ASCII show as
     *  '?') over the bound framebuffer, `scale` x the font's 7 px glyph height. */
    void draw(const std::string &text, int width, int height, float scale);

  private:
    explicit Hud(std::unique_ptr<testing::PixelOverlay> overlay);
    std::unique_ptr<testing::PixelOverlay> mOverlay;
};

} // namespace loamap::view

// SPDX-License-Identifier: MIT
// Depth cues (thesis 3.9.3): the sun's depth map. The city's blocks, buildings and landmarks
// and the terrain are drawn from the sun, orthographically, over a disc about the look-at
// that follows the camera's distance; every receiver compares its own depth with the map
// (chunks/shadow.glsl). The map is redrawn only when what it shows changes.
#pragma once

#include "gl/Objects.h"

#include <array>
#include <functional>

namespace loamap {

/** The sun's view of a disc: the receivers' lookup and the casters' projection. */
struct SunView {
    glm::dmat4 viewProj{1.0};     ///< ENU -> clip space of the map (orthographic)
    glm::dmat4 lookup{1.0};       ///< ENU -> the map's uv and depth in [0, 1]
    std::array<double, 3> disc{}; ///< centre x, y and radius (m) the map covers
    double texelM = 0.0;          ///< a texel's side on a plane across the sun's rays
    bool operator==(const SunView &) const = default;
};

/**
 * The sun (`towardsSun`, ENU, need not be unit) seeing the upright cylinder over the disc of
 * `radiusM` about `centre`, from `bottomM` to `topM`, into `sizePx` texels a side. The map's
 * window is snapped to whole texels in the sun's frame, so a camera that pans moves the
 * shadows' edges by whole texels (they do not crawl), and the disc's centre to a sixteenth of
 * its radius, so a camera that moves a little keeps the same map.
 */
SunView sunView(glm::dvec3 towardsSun, glm::dvec2 centre, double radiusM, double bottomM,
                double topM, int sizePx);

/** The disc the map covers for a camera `distanceM` from its look-at: twice that distance,
 *  in steps of a quarter octave (a zoom keeps the map for a while), at most `capM`. */
double shadowRadiusM(double distanceM, double capM);

class ShadowMap {
  public:
    /** Needs a current context: makes the 1x1 fully lit map bound when there is none. */
    ShadowMap();
    /** Draws `draw` (the caller has set the frame block to a SunView's viewProj) into a
     *  `sizePx` square depth map in the shadow casters' state; restores the framebuffer that
     *  was bound. */
    void render(int sizePx, const std::function<void()> &draw);
    /** The map to sample: the last rendered one, or the lit 1x1 (`lit`). */
    const gl::Texture &texture(bool lit) const { return lit || !mMap ? mLit : mMap; }
    /** Texels a side for a viewport: about 1.5 per pixel along its diagonal's mean, in
     *  multiples of 64, 512 .. kMaxSize (a fill-bound GPU pays per texel). */
    static int sizeFor(int width, int height);
    static constexpr int kMaxSize = 2048;

  private:
    gl::Texture mLit{gl::NoCreate};
    gl::Texture mMap{gl::NoCreate};
    gl::Framebuffer mFbo{gl::NoCreate};
    int mSize = 0;
};

} // namespace loamap

// SPDX-License-Identifier: MIT
// The renderer's labels: placement after the deformation chain (the bend for roads
// and points, the landmark frame for landmark names) and the SDF pass, last in the frame.
#pragma once

#include "labels/LabelPass.h"
#include "labels/LabelPlacer.h"
#include "labels/MarkerPass.h"

#include <loamap/Camera.h>
#include <loamap/MapRenderer.h>

namespace loamap {

class LabelLayer {
  public:
    explicit LabelLayer(const pack::Manifest &manifest)
        : mPlacer(manifest), mPass(manifest.glyphs) {}
    /** This frame's candidates seen from `camera` through `bend` (LabelPlacer::gather). */
    void gather(const Camera &camera, const Bend &bend, int width, int height,
                const LabelOptions &options, std::optional<double> timeS,
                std::span<const LandmarkState> landmarks,
                std::span<const ContourLabelAnchor> contours);
    /** Places the gathered labels of every layer in one placement, the first layer's
     *  attribution and markers first (`extras`). */
    static void placeTogether(std::span<LabelLayer *const> layers, const LabelExtras &extras);
    /** Draws what was placed: markers, then labels, POIs and the attribution, into `stats`. */
    void draw(const gl::Program &program, const gl::Program &markerProgram, int width, int height,
              const LabelOptions &options, FrameStats &stats);
    /** The markers' images changed (GL: the image atlas is rebuilt). */
    void setMarkers(std::span<const Marker> markers) { mMarkers.setMarkers(markers); }
    /** Forgets the GL objects (inside a gl::ContextLostScope); the markers must be set again. */
    void forgetGl() { mPass.forgetGl(), mMarkers.forgetGl(); }
    /** The labels placed in the last frame (fading ones included). */
    const LabelFrame &frame() const noexcept { return mFrame; }
    /** No label of the last frame is fading in or out. */
    bool settled() const;
    void setRoute(std::span<const glm::dvec2> routeM) { mPlacer.setRoute(routeM); }

  private:
    // This frame's projection, from gather to placeTogether (markers are projected there).
    glm::dmat4 mViewProjection{1.0};
    Bend mBend;
    int mWidth = 0, mHeight = 0;
    bool project(const glm::dvec3 &pointEnu, glm::dvec2 &pixel) const;
    LabelPlacer mPlacer;
    LabelPass mPass;
    MarkerPass mMarkers;
    LabelFrame mFrame;
};

} // namespace loamap

// SPDX-License-Identifier: MIT
#include "LabelLayer.h"

#include <algorithm>

namespace loamap {

void LabelLayer::draw(const gl::Program &program, const gl::Program &markerProgram,
                      const Camera &camera, const Bend &bend, int width, int height,
                      const LabelOptions &options, std::optional<double> timeS,
                      std::span<const LandmarkState> landmarks,
                      std::span<const ContourLabelAnchor> contours, const LabelExtras &extras,
                      FrameStats &stats) {
    const glm::dmat4 vp = camera.viewProjection(double(width) / height); // once a frame
    const ProjectFn project = [&](const glm::dvec3 &p, glm::dvec2 &px) {
        const glm::dvec3 w = Camera::projectWith(vp, bendPoint(bend, p), width, height);
        if (!(w.z >= -1.0 && w.z <= 1.0)) return false; // behind the camera or beyond far
        px = glm::dvec2(w.x, w.y);
        return true;
    };
    mFrame = mPlacer.place(project, width, height, options, timeS, landmarks, contours, extras);
    stats.labelsDrawn = std::uint32_t(mFrame.labels.size());
    stats.labelCandidates = std::uint32_t(mFrame.candidates);
    stats.labelPlacementMs = mFrame.placementMs;
    if (const std::uint64_t n = mMarkers.draw(markerProgram, mFrame.images, width, height)) {
        stats.triangles += n;
        stats.drawCalls++;
    }
    if (const std::uint64_t n = mPass.draw(program, mFrame.glyphs, width, height, options)) {
        stats.triangles += n;
        stats.drawCalls++;
    }
}

bool LabelLayer::settled() const {
    return std::all_of(mFrame.labels.begin(), mFrame.labels.end(),
                       [](const PlacedLabel &p) { return p.opacity >= 0.999f; });
}

} // namespace loamap

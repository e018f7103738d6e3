// SPDX-License-Identifier: MIT
#include "LabelLayer.h"

#include <algorithm>
#include <vector>

namespace loamap {

bool LabelLayer::project(const glm::dvec3 &p, glm::dvec2 &px) const {
    const glm::dvec3 w = Camera::projectWith(mViewProjection, bendPoint(mBend, p), mWidth, mHeight);
    if (!(w.z >= -1.0 && w.z <= 1.0)) return false; // behind the camera or beyond far
    px = glm::dvec2(w.x, w.y);
    return true;
}

void LabelLayer::gather(const Camera &camera, const Bend &bend, int width, int height,
                        const LabelOptions &options, std::optional<double> timeS,
                        std::span<const LandmarkState> landmarks,
                        std::span<const ContourLabelAnchor> contours) {
    mViewProjection = camera.viewProjection(double(width) / height); // once a frame
    mBend = bend, mWidth = width, mHeight = height;
    mPlacer.gather([this](const glm::dvec3 &p, glm::dvec2 &px) { return project(p, px); }, width,
                   height, options, timeS, landmarks, contours);
}

void LabelLayer::placeTogether(std::span<LabelLayer *const> layers, const LabelExtras &extras) {
    if (layers.empty()) return;
    std::vector<LabelPlacer *> placers;
    for (LabelLayer *l : layers)
        placers.push_back(&l->mPlacer);
    const LabelLayer &first = *layers.front();
    LabelPlacer::placeTogether(
        placers, [&](const glm::dvec3 &p, glm::dvec2 &px) { return first.project(p, px); }, extras);
    for (LabelLayer *l : layers)
        l->mFrame = l->mPlacer.finish();
}

void LabelLayer::draw(const gl::Program &program, const gl::Program &markerProgram, int width,
                      int height, const LabelOptions &options, FrameStats &stats) {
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

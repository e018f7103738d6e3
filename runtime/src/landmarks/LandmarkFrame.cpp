// SPDX-License-Identifier: MIT
#include "LandmarkFrame.h"

#include <algorithm>
#include <cmath>

namespace loamap {

namespace {
constexpr float kSettleShare = 0.005f;

glm::vec2 offsetIn(const std::unordered_map<std::uint32_t, glm::vec2> &offsets, std::uint32_t id) {
    auto it = offsets.find(id);
    return it != offsets.end() ? it->second : glm::vec2(0.0f);
}
} // namespace

void LandmarkFrame::evaluate(const std::vector<pack::Landmark> &landmarks, const LandmarkOptions &o,
                             const glm::dvec3 &eyeEnu, const Frustum &frustum, bool advance,
                             std::span<const float> groundM,
                             const std::function<void(std::vector<LandmarkState> &)> &confine) {
    std::vector<std::pair<float, LandmarkState>> candidates;
    if (o.enabled) {
        for (std::size_t i = 0; i < landmarks.size(); ++i) {
            const pack::Landmark &l = landmarks[i];
            const float ground = i < groundM.size() ? groundM[i] : 0.0f;
            // The distance to where the landmark is drawn: its centroid moved by last frame's
            // displacement, so that a landmark pushed along the view keeps its projected size
            // (picking measures from the offsets the shown frame measured from).
            const glm::vec2 offset = offsetIn(mLastOffsets, l.featureId);
            const glm::vec2 measured = advance ? offset : offsetIn(mMeasuredFrom, l.featureId);
            const glm::dvec3 c(l.centroidM[0] + measured.x, l.centroidM[1] + measured.y, ground);
            const float d = float(glm::distance(eyeEnu, c));
            const float dStart = o.dStartOverrideM ? *o.dStartOverrideM : l.dStartM;
            const float dEnd = std::max(l.dEndM, dStart * 1.01f);
            const float eps =
                std::isinf(dEnd) ? o.epsilonFraction * dStart : o.epsilonFraction * (dEnd - dStart);
            const float s = std::min(landmarkScale(d, dStart, dEnd, eps, o.breathing), o.maxScale);
            if (s <= 1.0001f) continue;
            // In view: the scaled landmark's bounding box, grown by its zone.
            const float zone = o.zeta * s * l.radiusM;
            const std::array<float, 6> box{
                l.centroidM[0] - zone, l.centroidM[1] - zone, ground,
                l.centroidM[0] + zone, l.centroidM[1] + zone, ground + l.heightM * s};
            if (!boxInFrustum(frustum, box)) continue;
            LandmarkState st;
            st.featureId = l.featureId;
            st.centreEnu = glm::vec2(l.centroidM[0], l.centroidM[1]);
            st.radiusM = l.radiusM;
            st.scale = s;
            st.offsetM = offset;
            candidates.emplace_back(l.weight, st);
        }
    }
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const auto &a, const auto &b) { return a.first > b.first; });
    const std::size_t keep = std::min<std::size_t>(
        candidates.size(), std::size_t(std::clamp(o.maxLandmarks, 0, LOAMAP_MAX_LANDMARKS)));
    mActive.clear();
    for (std::size_t i = 0; i < keep; ++i)
        mActive.push_back(candidates[i].second);
    if (!advance) {
        if (!confine) return;
        // The shown frame's scales (the cages cap them from the landmark's place alone) and its
        // offsets as they were.
        const std::vector<LandmarkState> shown = mActive;
        confine(mActive);
        for (std::size_t k = 0; k < mActive.size(); ++k)
            mActive[k].offsetM = shown[k].offsetM;
        return;
    }
    DisplacementSettings ds;
    ds.zeta = o.zeta;
    float minStep = 1e30f;
    for (const auto &l : mActive)
        minStep = std::min(minStep, o.maxOffsetStep * l.scale * l.radiusM);
    ds.maxStepM = mActive.empty() ? 0.0f : std::max(minStep, 0.01f);
    resolveDisplacement(mActive, ds);
    if (confine) { // inside their cages, from where the repulsion put them
        confine(mActive);
        // The repulsion and the cage meet in a limit they approach, or circle, a step a frame:
        // closer than kSettleShare of its enlarged radius the landmark stays put, so the map
        // comes to rest.
        // And like the repulsion, the cage moves a landmark at most maxOffsetStep s r a frame.
        for (LandmarkState &l : mActive) {
            const auto it = mLastOffsets.find(l.featureId);
            if (it == mLastOffsets.end()) continue;
            const glm::vec2 step = l.offsetM - it->second;
            const float len = glm::length(step), most = o.maxOffsetStep * l.scale * l.radiusM;
            if (len < std::max(0.01f, kSettleShare * l.scale * l.radiusM))
                l.offsetM = it->second;
            else if (most > 0.0f && len > most)
                l.offsetM = it->second + step * (most / len);
        }
    }
    mMeasuredFrom = mLastOffsets;
    mLastOffsets.clear();
    for (const auto &l : mActive)
        mLastOffsets[l.featureId] = l.offsetM;
}

gl::LandmarkBlock LandmarkFrame::block(const LandmarkOptions &o) const {
    gl::LandmarkBlock b{};
    for (std::size_t k = 0; k < mActive.size(); ++k) {
        const LandmarkState &l = mActive[k];
        const glm::vec2 c = l.centreEnu + l.offsetM;
        b.centre[k][0] = c.x, b.centre[k][1] = c.y, b.centre[k][2] = l.radiusM,
        b.centre[k][3] = l.scale;
    }
    b.count[0] = int(mActive.size());
    b.count[1] = o.clipBlocks ? 1 : 0;
    b.params[0] = o.zeta;
    return b;
}

} // namespace loamap

// SPDX-License-Identifier: MIT
#include "FrameUniforms.h"

#include "loa/LoaSelection.h"

#include <algorithm>

namespace loamap {

gl::FrameBlock frameBlock(const Camera &camera, double aspect, const MapStyle &style,
                          const Bend &bend) {
    gl::FrameBlock b{};
    // Matrices are built in double on the CPU and rounded to float once for the GPU.
    const glm::mat4 vp(camera.viewProjection(aspect));
    std::copy_n(&vp[0][0], 16, b.viewProj);
    const glm::vec3 eye(camera.eyeEnu), light = glm::normalize(style.towardsLightEnu);
    for (int i = 0; i < 3; ++i)
        b.eyeEnu[i] = eye[i], b.lightDirEnu[i] = light[i];
    b.ambient = style.ambient;
    for (int i = 0; i < 3; ++i)
        b.fog[i] = style.skyHorizon[i];
    // The pedestrian bend lifts the far ground into view up to the end of its arc: the fog
    // starts no nearer, so the city it lifts stays legible.
    double fog = style.fogDistanceFactor * camera.distanceM();
    if (bend.active() && bend.sigma > 0.0 && style.fogDistanceFactor > 0.0)
        fog = std::max(fog, bend.s0M + bend.radiusM * bend.angleRad);
    b.fog[3] = bend.active() ? float(fog) : 0.0f;
    // The sun's map (shadow[0], the matrix, the disc) is the renderer's to add once drawn.
    b.shadow[1] = style.depthCues != DepthCues::Off ? style.contactStrength : 0.0f;
    return b;
}

gl::LoaBlock loaBlock(const pack::Manifest &m, const LoaOptions &o, float snap,
                      const glm::dvec3 &referenceEnu) {
    gl::LoaBlock b{};
    const std::size_t n = std::min<std::size_t>(m.loas.size(), LOAMAP_MAX_LOAS);
    for (std::size_t k = 0; k < n; ++k) {
        const loa::Range r = loa::rangeOf(m, o, std::uint32_t(k));
        std::copy(r.begin(), r.end(), b.range[k]);
    }
    b.count = int(m.loas.size());
    b.transition = int(o.transition);
    b.snap = snap;
    for (int i = 0; i < 3; ++i)
        b.reference[i] = float(referenceEnu[i]);
    return b;
}

gl::BendBlock bendBlock(const Bend &bd) {
    gl::BendBlock b{};
    b.enabled = bd.active() ? 1 : 0;
    for (int i = 0; i < 3; ++i)
        b.origin[i] = float(bd.originEnu[i]), b.forward[i] = float(bd.forwardEnu[i]);
    b.params[0] = float(bd.s0M), b.params[1] = float(bd.radiusM), b.params[2] = float(bd.angleRad);
    b.params[3] = float(bd.sigma);
    return b;
}

} // namespace loamap

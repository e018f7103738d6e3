// SPDX-License-Identifier: MIT
#include "PuckPass.h"

#include "gl/Draw.h"
#include "gl/Interface.h"

#include <cmath>
#include <vector>

namespace loamap {

std::uint64_t PuckPass::draw(const gl::Program &program, const Camera &camera, int height,
                             const ShownLocation &s, double groundZ, float pixelRatio) {
    if (!s.valid) return 0;
    if (mQuad.indexCount == 0) {
        const std::vector<glm::vec2> corners = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
        constexpr gl::VertexAttribute layout[] = {{gl::kAttrPosition, 2, GL_FLOAT, 0}};
        constexpr std::uint32_t indices[] = {0, 1, 2, 0, 2, 3};
        mQuad.upload(corners, layout, indices);
    }
    const bool heading = std::isfinite(s.headingDeg);
    program.use();
    program.set("u_centre", glm::vec3(float(s.positionM.x), float(s.positionM.y), float(groundZ)));
    program.set("u_headingRad", heading ? float(glm::radians(s.headingDeg)) : 0.0f);
    program.set("u_metresPerPxAt1M",
                float(2.0 * std::tan(glm::radians(camera.fovYDeg) * 0.5) / std::max(height, 1)));
    program.set("u_liftM", 3.0f); // above the road surfaces and the route ribbon
    program.set("u_colour", s.stale ? kPuckStaleColour : kPuckColour);
    std::uint64_t triangles = 0;
    // The accuracy circle, on the ground, where it is in front only.
    if (s.accuracyM > 0.0) {
        program.set("u_shape", 2);
        program.set("u_sizePx", 0.0f);
        program.set("u_radiusM", float(s.accuracyM));
        program.set("u_alpha", 1.0f);
        gl::setPassState(gl::PassState::OverlayInFront);
        gl::drawTriangles(mQuad.vao, mQuad.indexCount);
        triangles += 2;
    }
    program.set("u_shape", heading ? 0 : 1);
    program.set("u_sizePx", kPuckSizePx * pixelRatio);
    program.set("u_radiusM", 0.0f);
    program.set("u_alpha", 1.0f);
    gl::setPassState(gl::PassState::OverlayInFront);
    gl::drawTriangles(mQuad.vao, mQuad.indexCount);
    program.set("u_alpha", kPuckHiddenAlpha);
    gl::setPassState(gl::PassState::OverlayBehind);
    gl::drawTriangles(mQuad.vao, mQuad.indexCount);
    gl::setPassState(gl::PassState::Opaque);
    return triangles + 4;
}

} // namespace loamap

// SPDX-License-Identifier: MIT
#include "RoutePass.h"

#include "gl/Draw.h"
#include "gl/Interface.h"

#include <cmath>

namespace loamap {

RouteRibbon routeRibbon(std::span<const glm::dvec3> p) {
    RouteRibbon r;
    if (p.size() < 2) return r;
    double along = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const glm::vec3 here(p[i]), before(p[i > 0 ? i - 1 : i]),
            after(p[i + 1 < p.size() ? i + 1 : i]);
        if (i > 0) along += glm::distance(glm::dvec2(p[i - 1]), glm::dvec2(p[i]));
        r.vertices.push_back({here, before, after, -1.0f, float(along)});
        r.vertices.push_back({here, before, after, +1.0f, float(along)});
    }
    for (std::uint32_t i = 0; i + 1 < p.size(); ++i) {
        const std::uint32_t a = 2 * i, b = 2 * i + 1, c = 2 * i + 2, d = 2 * i + 3;
        r.indices.insert(r.indices.end(), {a, b, d, a, d, c});
    }
    return r;
}

void uploadRibbon(gl::Mesh &mesh, const RouteRibbon &r) {
    using V = RouteRibbon::Vertex;
    constexpr gl::VertexAttribute layout[] = {{gl::kAttrPosition, 3, GL_FLOAT, offsetof(V, point)},
                                              {gl::kAttrNormal, 3, GL_FLOAT, offsetof(V, previous)},
                                              {gl::kAttrColor, 3, GL_FLOAT, offsetof(V, next)},
                                              {gl::kAttrStepNormal, 1, GL_FLOAT, offsetof(V, side)},
                                              {gl::kAttrFeature, 1, GL_FLOAT, offsetof(V, along)}};
    mesh.upload(r.vertices, layout, r.indices);
}

float metresPerPxAt1M(const Camera &camera, int height) {
    return float(2.0 * std::tan(glm::radians(camera.fovYDeg) * 0.5) / std::max(height, 1));
}

void RoutePass::set(std::span<const glm::dvec3> pointsEnu) {
    mRibbon = routeRibbon(pointsEnu);
    mUploaded = false;
}

void RoutePass::clear() { mRibbon = {}, mUploaded = false; }

std::uint64_t RoutePass::draw(const gl::Program &program, const Camera &camera, int height,
                              const RouteOverlayOptions &o, double travelledM,
                              float opacity) const {
    if (empty()) return 0;
    if (!mUploaded) uploadRibbon(mMesh, mRibbon), mUploaded = true;
    program.use();
    program.set("u_colour", o.colour);
    program.set("u_widthPx", o.widthPx);
    program.set("u_minWidthM", o.minWidthM);
    program.set("u_metresPerPxAt1M", metresPerPxAt1M(camera, height));
    program.set("u_liftM", o.liftM);
    program.set("u_travelledM", float(travelledM));
    program.set("u_alpha", opacity);
    gl::setPassState(gl::PassState::OverlayInFront);
    gl::drawTriangles(mMesh.vao, mMesh.indexCount);
    program.set("u_alpha", o.hiddenAlpha * opacity);
    gl::setPassState(gl::PassState::OverlayBehind);
    gl::drawTriangles(mMesh.vao, mMesh.indexCount);
    gl::setPassState(gl::PassState::Opaque);
    return 2 * std::uint64_t(mMesh.indexCount / 3);
}

} // namespace loamap

// SPDX-License-Identifier: MIT
#include <loamap/NonLinearView.h>

#include <algorithm>
#include <cmath>

namespace loamap {

glm::dvec3 Bend::rightEnu() const { return glm::cross(forwardEnu, glm::dvec3(0.0, 0.0, 1.0)); }

CurvePoint bendCurve(const Bend &b, double d) {
    const double sigma = b.sigma < 0.0 ? -1.0 : 1.0;
    const double alpha = std::abs(b.angleRad);
    if (d <= b.s0M || alpha <= 1e-9) return {{d, 0.0}, {0.0, 1.0}, 0.0};
    const double length = b.radiusM * alpha;
    if (d <= b.s0M + length) {
        const double theta = (d - b.s0M) / b.radiusM;
        return {{b.s0M + b.radiusM * std::sin(theta), sigma * b.radiusM * (1.0 - std::cos(theta))},
                {-sigma * std::sin(theta), std::cos(theta)},
                theta};
    }
    // Straight on at angle α from the arc's end: C¹ there, arc length still d.
    const glm::dvec2 end(b.s0M + b.radiusM * std::sin(alpha),
                         sigma * b.radiusM * (1.0 - std::cos(alpha)));
    const glm::dvec2 tangent(std::cos(alpha), sigma * std::sin(alpha));
    return {
        end + tangent * (d - b.s0M - length), {-sigma * std::sin(alpha), std::cos(alpha)}, alpha};
}

glm::dvec3 bendPoint(const Bend &b, glm::dvec3 p) {
    if (!b.active()) return p;
    const glm::dvec3 rel = p - b.originEnu;
    const glm::dvec3 r = b.rightEnu();
    const double d = glm::dot(rel, b.forwardEnu), l = glm::dot(rel, r), h = rel.z;
    if (d <= b.s0M) return p;
    const CurvePoint c = bendCurve(b, d);
    const double fx = c.c.x + h * c.n.x, uz = c.c.y + h * c.n.y;
    return b.originEnu + l * r + fx * b.forwardEnu + glm::dvec3(0.0, 0.0, uz);
}

glm::dvec3 bendNormal(const Bend &b, glm::dvec3 p, glm::dvec3 n) {
    if (!b.active()) return n;
    const double d = glm::dot(p - b.originEnu, b.forwardEnu);
    if (d <= b.s0M) return n;
    const double angle = (b.sigma < 0.0 ? -1.0 : 1.0) * bendCurve(b, d).thetaRad;
    // Rotation in the (f̂, û) plane: f̂ tips towards σû as the ground turns up (σ = +1).
    const double nf = glm::dot(n, b.forwardEnu), nu = n.z;
    const glm::dvec3 r = b.rightEnu();
    const double nr = glm::dot(n, r);
    const double c = std::cos(angle), s = std::sin(angle);
    return nr * r + (c * nf - s * nu) * b.forwardEnu + glm::dvec3(0.0, 0.0, s * nf + c * nu);
}

namespace {
// The bird's-eye horizon (the far ground's tangent, at depression alpha) sits this share of
// the field of view below the top edge: alpha = pitch - share * fov.
constexpr double kBirdsEyeHorizonShare = 0.2;
} // namespace

Bend bendFor(const Camera &camera, ViewMode mode,
             const std::optional<std::array<double, 4>> &dataBoundsM) {
    Bend b;
    const glm::dvec3 f = camera.forward();
    glm::dvec2 flat(f.x, f.y);
    if (glm::length(flat) < 1e-9)
        flat = glm::dvec2(camera.upEnu.x, camera.upEnu.y); // straight down
    flat = glm::normalize(flat);
    b.forwardEnu = glm::dvec3(flat, 0.0);
    b.originEnu = glm::dvec3(camera.eyeEnu.x, camera.eyeEnu.y, 0.0);
    const double focus = std::max(
        10.0, glm::dot(glm::dvec3(camera.targetEnu.x, camera.targetEnu.y, 0.0) - b.originEnu,
                       b.forwardEnu));
    b.s0M = focus;
    if (mode == ViewMode::Perspective) {
        b.angleRad = 0.0;
        return b;
    }
    b.sigma = mode == ViewMode::BirdsEye ? -1.0 : 1.0;
    const double pitch = std::clamp(camera.pitchDeg(), 0.0, 90.0);
    if (mode == ViewMode::BirdsEye) {
        // Bird's-eye is for a camera looking down (thesis Fig. 4.14): the ground bends away by
        // a little less than the pitch, so a horizon appears a fifth of the view below the top
        // edge with the far city standing side-on on it, its silhouette against the sky. Staying
        // below the pitch, the bend never turns the ground's back to the camera; growing with
        // it, the bend gives even a view straight down a horizon.
        b.angleRad = glm::radians(std::max(0.0, pitch - kBirdsEyeHorizonShare * camera.fovYDeg));
        b.radiusM = std::max(50.0, 0.5 * camera.distanceM());
        return b;
    }
    // Pedestrian is for a low camera: the bend fades out as the view approaches straight
    // down (pitch 90), where a map needs none.
    const double fade = std::clamp((90.0 - pitch) / 60.0, 0.0, 1.0);
    // The end of the arc (tilted by α towards the camera) lands on the top edge of the view:
    // then the bent-up far area fills the upper screen, seen nearly from above, instead of
    // rising out of the picture. Elevation of the arc end from the eye (height h above o):
    // tan e = (R(1 - cos α) - h) / (s0 + R sin α) = tan(fov/2 - pitch).
    const double h = std::max(1.0, camera.eyeEnu.z);
    const double t = std::tan(glm::radians(0.5 * camera.fovYDeg - pitch));
    const auto aboveTopEdge = [&](double alpha, double radius) { // > 0: the end is above it
        return radius * (1.0 - std::cos(alpha)) - h - t * (b.s0M + radius * std::sin(alpha));
    };
    // With the data's box: the arc spans the data ahead of the focus (its farthest corner
    // along the view, within the camera's far plane), so the whole city ahead shows from
    // above. R = that length / α; α is the angle whose arc then ends on the top edge (the
    // end rises with α at a fixed length), at most 90° (the ground facing the camera).
    if (dataBoundsM) {
        const auto &d = *dataBoundsM;
        double reach = 0.0;
        for (const glm::dvec2 c : {glm::dvec2(d[0], d[1]), glm::dvec2(d[2], d[1]),
                                   glm::dvec2(d[0], d[3]), glm::dvec2(d[2], d[3])})
            reach = std::max(reach, glm::dot(c - glm::dvec2(b.originEnu), flat));
        const double length = std::min(reach, camera.farM) - b.s0M;
        if (length > 0.25 * b.s0M &&
            aboveTopEdge(glm::radians(90.0), length / glm::radians(90.0)) > 0.0) {
            double lo = 1e-3, hi = glm::radians(90.0);
            if (aboveTopEdge(lo, length / lo) < 0.0) {
                for (int i = 0; i < 50; ++i) {
                    const double mid = 0.5 * (lo + hi);
                    (aboveTopEdge(mid, length / mid) > 0.0 ? hi : lo) = mid;
                }
                b.angleRad = fade * hi;
                b.radiusM = std::max(50.0, length / hi);
                return b;
            }
        }
    }
    // Without it (or when the data ends short of the top edge): α = 60° and the R that ends
    // the arc on the top edge.
    b.angleRad = glm::radians(60.0) * fade;
    const double denom = (1.0 - std::cos(b.angleRad)) - t * std::sin(b.angleRad);
    b.radiusM = denom > 0.05 ? (h + t * b.s0M) / denom : 2.0 * b.s0M;
    b.radiusM = std::clamp(b.radiusM, 50.0, 20.0 * b.s0M);
    return b;
}

Bend mixBends(const Bend &a, const Bend &b, double t) {
    Bend m = b;
    // Signed angle σα blends, so switching bird's-eye <-> pedestrian passes through flat.
    const double sa = (a.sigma < 0 ? -1.0 : 1.0) * a.angleRad,
                 sb = (b.sigma < 0 ? -1.0 : 1.0) * b.angleRad;
    const double s = sa + (sb - sa) * t;
    m.sigma = s < 0.0 ? -1.0 : 1.0;
    m.angleRad = std::abs(s);
    m.s0M = a.s0M + (b.s0M - a.s0M) * t;
    m.radiusM = a.radiusM + (b.radiusM - a.radiusM) * t;
    return m;
}

} // namespace loamap

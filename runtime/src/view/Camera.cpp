// SPDX-License-Identifier: MIT
#include <loamap/Camera.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace loamap {

Camera Camera::lookAt(glm::dvec3 targetEnu, double distanceM, double pitchDeg, double headingDeg) {
    const double pitch = glm::radians(std::clamp(pitchDeg, -89.9, 90.0));
    const double heading = glm::radians(headingDeg);
    const glm::dvec3 forward(std::sin(heading) * std::cos(pitch),
                             std::cos(heading) * std::cos(pitch), -std::sin(pitch));
    // Right vector from the heading alone, so a straight-down view (pitch 90) keeps a
    // well-defined "up" on screen: the heading direction.
    const glm::dvec3 right(std::cos(heading), -std::sin(heading), 0.0);
    Camera c;
    c.targetEnu = targetEnu;
    c.eyeEnu = targetEnu - forward * distanceM;
    c.upEnu = glm::normalize(glm::cross(right, forward));
    // A near plane at 1/1000 of the distance keeps depth precision in a 24-bit buffer.
    c.nearM = std::max(0.1, distanceM * 1e-3);
    c.farM = std::max(1000.0, distanceM * 20.0);
    return c;
}

Camera Camera::fromEye(glm::dvec3 eyeEnu, double pitchDeg, double headingDeg) {
    // Same orientation as lookAt, with the target 100 m ahead; planes sized by the height.
    Camera c = lookAt(glm::dvec3(0.0), 100.0, pitchDeg, headingDeg);
    const glm::dvec3 f = c.forward();
    c.eyeEnu = eyeEnu;
    c.targetEnu = eyeEnu + f * 100.0;
    const double h = std::max(10.0, std::abs(eyeEnu.z));
    c.nearM = std::max(0.1, h * 1e-3);
    c.farM = std::max(1000.0, h * 50.0);
    return c;
}

double Camera::distanceM() const { return glm::distance(eyeEnu, targetEnu); }

double Camera::pitchDeg() const {
    const glm::dvec3 f = forward();
    return glm::degrees(std::asin(std::clamp(-f.z, -1.0, 1.0)));
}

double Camera::headingDeg() const {
    const glm::dvec3 f = forward();
    // Straight down the heading lives in the up vector (lookAt keeps it on screen-up).
    const glm::dvec2 h =
        std::hypot(f.x, f.y) > 1e-9 ? glm::dvec2(f.x, f.y) : glm::dvec2(upEnu.x, upEnu.y);
    double deg = glm::degrees(std::atan2(h.x, h.y));
    return deg < 0.0 ? deg + 360.0 : deg;
}

Camera Camera::orbit(double d) const {
    Camera c = lookAt(targetEnu, distanceM(), pitchDeg(), headingDeg() + d);
    c.fovYDeg = fovYDeg;
    return c;
}

Camera Camera::zoom(double factor) const {
    Camera c = lookAt(targetEnu, distanceM() * std::max(factor, 1e-6), pitchDeg(), headingDeg());
    c.fovYDeg = fovYDeg;
    return c;
}

Camera Camera::tilt(double d) const {
    Camera c = lookAt(targetEnu, distanceM(), std::clamp(pitchDeg() + d, 0.0, 90.0), headingDeg());
    c.fovYDeg = fovYDeg;
    return c;
}

glm::dvec3 Camera::forward() const { return glm::normalize(targetEnu - eyeEnu); }

glm::dmat4 Camera::view() const { return glm::lookAt(eyeEnu, targetEnu, upEnu); }

glm::dmat4 Camera::projection(double aspect) const {
    return glm::perspective(glm::radians(fovYDeg), aspect, nearM, farM);
}

glm::dmat4 Camera::viewProjection(double aspect) const { return projection(aspect) * view(); }

glm::dvec3 Camera::projectToPixel(glm::dvec3 pointEnu, int width, int height) const {
    return projectWith(viewProjection(static_cast<double>(width) / height), pointEnu, width,
                       height);
}

glm::dvec3 Camera::projectWith(const glm::dmat4 &vp, glm::dvec3 pointEnu, int width, int height) {
    const glm::dvec4 clip = vp * glm::dvec4(pointEnu, 1.0);
    if (clip.w <= 0.0) return {0.0, 0.0, 2.0};
    const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
    return {(ndc.x * 0.5 + 0.5) * width, (0.5 - ndc.y * 0.5) * height, ndc.z};
}

} // namespace loamap

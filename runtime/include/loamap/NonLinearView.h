// SPDX-License-Identifier: MIT
// Non-linear (multi-perspective) views (thesis 4.5.3, after Lorenz et al. 2008 and Pasewaldt
// et al. 2011): the ground bends along a curve that depends on the camera. The C++ twin of
// shaders_es/chunks/projection.glsl; culling and picking use it, and a GL test checks both
// agree to 1e-4 m.
#pragma once

#include <loamap/Camera.h>

#include <glm/glm.hpp>

#include <array>
#include <optional>

namespace loamap {

enum class ViewMode {
    Perspective, ///< no bend
    BirdsEye,    ///< far part bends down: map-like lower screen, skyline in the upper part
    Pedestrian,  ///< far part bends up: perspective lower part, map-like upper part
};

/** The curve's parameters and frame. */
struct Bend {
    glm::dvec3 originEnu{0.0};            ///< o: the camera's ground point (or a focus point)
    glm::dvec3 forwardEnu{0.0, 1.0, 0.0}; ///< f̂: camera forward flattened onto the ground
    double s0M = 500.0;                   ///< length of the flat focus section
    double radiusM = 500.0;               ///< R
    double angleRad = 0.0;                ///< α, the bend angle (0 = no bend)
    double sigma = -1.0;                  ///< -1 bird's-eye, +1 pedestrian

    glm::dvec3 rightEnu() const; ///< r̂ = f̂ × û
    bool active() const { return angleRad > 1e-6; }
};

/** Curve point C(d) and unit normal N(d) in the (forward, up) plane; d is ground distance. */
struct CurvePoint {
    glm::dvec2 c;
    glm::dvec2 n;
    double thetaRad; ///< bend angle reached at d (σ-free, 0..α)
};
CurvePoint bendCurve(const Bend &bend, double dM);

/** p' = o + l r̂ + (C_x + h N_x) f̂ + (C_z + h N_z) û; points behind the origin (d < 0) and
 *  within the focus section are unchanged. */
glm::dvec3 bendPoint(const Bend &bend, glm::dvec3 pointEnu);

/** A shading normal rotated by σθ about r̂ with the ground under `pointEnu`. */
glm::dvec3 bendNormal(const Bend &bend, glm::dvec3 pointEnu, glm::dvec3 normalEnu);

/** Preset parameters for a camera and mode: o = the camera's ground point, s0 = the ground
 *  distance to the look-at point (the focus, at least 10 m). Bird's-eye: α = pitch − 0.2 ×
 *  the vertical field of view (never below 0), so the horizon sits a fifth of the view below
 *  the top edge, and R = half the camera distance (at least 50 m). Pedestrian: α = 60° at
 *  pitch ≤ 30°, faded linearly to 0 at pitch 90° (a map view needs no bend), and the R that
 *  puts the end of the arc on the view's top edge. Perspective: α = 0.
 *  With `dataBoundsM` (the map's box, x0, y0, x1, y1), pedestrian fits the data instead: the
 *  arc spans the data ahead of the focus (to its farthest corner along the view, within the
 *  far plane) and ends on the top edge, which gives α (at most 90°, the same pitch fade) and
 *  R = that length / α; where the data ends short of the top edge, the preset applies. */
Bend bendFor(const Camera &camera, ViewMode mode,
             const std::optional<std::array<double, 4>> &dataBoundsM = std::nullopt);

/** Linear blend of two bends' scalar parameters (for animated mode switches). */
Bend mixBends(const Bend &a, const Bend &b, double t);

} // namespace loamap

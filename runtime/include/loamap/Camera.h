// SPDX-License-Identifier: MIT
#pragma once

#include <glm/glm.hpp>

namespace loamap {

/**
 * A perspective camera in the local ENU frame (x east, y north, z up, metres).
 * Pure math: no GL. `projectToPixel` is the model the render tests check pixels against.
 */
struct Camera {
    glm::dvec3 eyeEnu{0.0, -100.0, 100.0};
    glm::dvec3 targetEnu{0.0, 0.0, 0.0};
    glm::dvec3 upEnu{0.0, 0.0, 1.0};
    double fovYDeg = 45.0; ///< vertical field of view
    double nearM = 1.0;
    double farM = 100000.0;

    /**
     * Orbit camera: looks at `targetEnu` from `distanceM` metres. `pitchDeg` 0 looks
     * horizontally, 90 straight down; `headingDeg` 0 looks north, clockwise. Near and far
     * planes scale with the distance.
     */
    static Camera lookAt(glm::dvec3 targetEnu, double distanceM, double pitchDeg,
                         double headingDeg);

    /** A camera standing at `eyeEnu`, looking along pitch/heading (lookAt's conventions). */
    static Camera fromEye(glm::dvec3 eyeEnu, double pitchDeg, double headingDeg);

    /** Orbit parameters of this camera (inverse of lookAt): distance eye-target, pitch and
     *  heading in degrees with lookAt()'s conventions. */
    double distanceM() const;
    double pitchDeg() const;
    double headingDeg() const;
    /** Camera helpers for apps: each returns a new camera about the same target. */
    Camera orbit(double deltaHeadingDeg) const; ///< turn around the target
    Camera zoom(double factor) const;           ///< distance * factor (factor > 0)
    Camera tilt(double deltaPitchDeg) const;    ///< pitch + delta, clamped to [0, 90]

    /** Unit view direction. */
    glm::dvec3 forward() const;
    glm::dmat4 view() const;
    glm::dmat4 projection(double aspect) const;
    /** projection(aspect) * view(). */
    glm::dmat4 viewProjection(double aspect) const;

    /**
     * Window coordinates of `pointEnu` for a `width` x `height` viewport: x to the right
     * from the left edge, y downwards from the top edge, in pixels (pixel centres at .5);
     * z is the NDC depth. Points behind the camera give w <= 0 and are returned with z > 1.
     */
    glm::dvec3 projectToPixel(glm::dvec3 pointEnu, int width, int height) const;
    /** projectToPixel with a viewProjection() computed once (many points a frame). */
    static glm::dvec3 projectWith(const glm::dmat4 &viewProjection, glm::dvec3 pointEnu, int width,
                                  int height);
};

} // namespace loamap

// SPDX-License-Identifier: MIT
// Geometric landmark enhancement (thesis ch. 4): the CPU half. Pure math, no GL.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace loamap {

/**
 * blend(a, b, t) = a(1 - 3t^2 + 2t^3) + b(3t^2 - 2t^3), t clamped to [0, 1], the result clamped
 * to the interval between a and b.
 */
float landmarkBlend(float a, float b, float t);

/**
 * Scale factor s(d) of a landmark with visibility interval [dStart, dEnd] (thesis 4.4):
 * d / dStart inside (the landmark keeps the projected size it had at dStart), 1 outside,
 * joined by the cubic blend over [dStart - eps, dStart + eps] and [dEnd - eps, dEnd + eps],
 * and never below 1 (the thesis' start blend dips under 1 just before dStart).
 * `breathing` >= 0 (thesis future work) replaces d/dStart by (d/dStart)^(1 - breathing) so a
 * landmark still grows a little when approached; 0 is the thesis' formula.
 */
float landmarkScale(float distanceM, float dStartM, float dEndM, float epsM,
                    float breathing = 0.0f);

/** One enhanced landmark during displacement. */
struct LandmarkState {
    std::uint32_t featureId = 0;
    glm::vec2 centreEnu{0.0f}; ///< footprint centroid, undisplaced
    float radiusM = 0.0f;      ///< footprint radius r
    float scale = 1.0f;        ///< s
    glm::vec2 offsetM{0.0f};   ///< displacement of the centre
};

struct DisplacementSettings {
    float zeta = 2.0f; ///< distortion zone radius = zeta * s * r
    int maxIterations = 32;
    float fraction = 0.5f; ///< share of an overlap removed per iteration
    /** Largest change of one offset per call (metres): no frame-to-frame jumps. <= 0: none. */
    float maxStepM = 0.0f;
};

/**
 * Mutual repulsion (thesis 4.5.1): every pair whose distortion zones zeta(s_i r_i + s_j r_j)
 * overlap is pushed apart along the line between the displaced centres, the larger-scaled one
 * moving less (weights s_j/(s_i+s_j) and s_i/(s_i+s_j)), `fraction` of the overlap per
 * iteration, until no pair overlaps or maxIterations. Starts from the offsets in `landmarks`
 * (last frame's) and limits each offset's change to maxStepM. Returns the iterations used.
 */
int resolveDisplacement(std::vector<LandmarkState> &landmarks,
                        const DisplacementSettings &settings);

/**
 * The radial squeeze of a non-landmark object whose centre lies at `v` from a landmark's
 * displaced centre (thesis 4.5.2): new centre distance and uniform scale. Identity outside the
 * zone zeta*s*r.
 */
struct Squeeze {
    glm::vec2 translationM{0.0f};
    float scale = 1.0f;
    bool inside = false;
};
Squeeze landmarkSqueeze(glm::vec2 v, float radiusM, float scale, float zeta);

} // namespace loamap

// SPDX-License-Identifier: MIT
#include <loamap/NonLinearView.h>

#include <gtest/gtest.h>

using namespace loamap;

namespace {
Bend testBend(double sigma) {
    Bend b;
    b.originEnu = glm::dvec3(10.0, -20.0, 0.0);
    b.forwardEnu = glm::normalize(glm::dvec3(0.6, 0.8, 0.0));
    b.s0M = 300.0;
    b.radiusM = 200.0;
    b.angleRad = glm::radians(60.0);
    b.sigma = sigma;
    return b;
}
} // namespace

TEST(NonLinearViewTest, CurveIsC1AtBothJoints) {
    const Bend b = testBend(-1.0);
    for (double joint : {b.s0M, b.s0M + b.radiusM * b.angleRad}) {
        const double h = 1e-4;
        const glm::dvec2 l = bendCurve(b, joint - h).c, m = bendCurve(b, joint).c,
                         r = bendCurve(b, joint + h).c;
        EXPECT_LT(glm::length(r - l), 2.0 * h * 1.0001) << joint; // C0
        const glm::dvec2 tl = (m - l) / h, tr = (r - m) / h;
        EXPECT_LT(glm::length(tr - tl), 1e-3) << joint; // C1
        EXPECT_LT(glm::length(bendCurve(b, joint - h).n - bendCurve(b, joint + h).n), 1e-3);
    }
}

TEST(NonLinearViewTest, CurvePreservesArcLength) {
    for (double sigma : {-1.0, 1.0}) {
        const Bend b = testBend(sigma);
        double length = 0.0;
        glm::dvec2 prev = bendCurve(b, 0.0).c;
        for (double d = 0.05; d <= 2000.0; d += 0.05) {
            const glm::dvec2 c = bendCurve(b, d).c;
            length += glm::length(c - prev);
            prev = c;
        }
        EXPECT_NEAR(length, 2000.0, 1e-3);
    }
}

TEST(NonLinearViewTest, SigmaFlipsTheBendAndHeightFollowsTheNormal) {
    const Bend down = testBend(-1.0), up = testBend(1.0);
    const glm::dvec3 far = down.originEnu + down.forwardEnu * 800.0;
    EXPECT_LT(bendPoint(down, far).z, -10.0); // bird's-eye: the far part bends down
    EXPECT_GT(bendPoint(up, far).z, 10.0);    // pedestrian: up
    EXPECT_NEAR(bendPoint(down, far).z, -bendPoint(up, far).z, 1e-9);
    // A point 30 m up sits 30 m along the curve normal above its ground point.
    const glm::dvec3 ground = bendPoint(up, far), top = bendPoint(up, far + glm::dvec3(0, 0, 30));
    const CurvePoint c = bendCurve(up, 800.0);
    const glm::dvec3 n = c.n.x * up.forwardEnu + glm::dvec3(0, 0, c.n.y);
    EXPECT_LT(glm::length((top - ground) - 30.0 * n), 1e-9);
    // The shading normal of flat ground turns into the curve normal.
    EXPECT_LT(glm::length(bendNormal(up, far, glm::dvec3(0, 0, 1)) - n), 1e-9);
}

TEST(NonLinearViewTest, BehindTheCameraAndInTheFocusSectionNothingMoves) {
    const Bend b = testBend(1.0);
    for (glm::dvec3 p : {b.originEnu - b.forwardEnu * 50.0 + glm::dvec3(0, 0, 20),
                         b.originEnu + b.forwardEnu * 299.0, b.originEnu + b.rightEnu() * 400.0})
        EXPECT_EQ(bendPoint(b, p), p);
}

TEST(NonLinearViewTest, PresetsFadeWithPitchAndModeSwitchPassesThroughFlat) {
    const Camera low = Camera::lookAt(glm::dvec3(0.0), 500.0, 20.0, 0.0);
    const Camera top = Camera::lookAt(glm::dvec3(0.0), 500.0, 90.0, 0.0);
    // Bird's-eye bends by the pitch less a fifth of the field of view (the horizon sits a fifth
    // of the view below the top edge), so a top view gets a horizon too.
    EXPECT_NEAR(bendFor(low, ViewMode::BirdsEye).angleRad, glm::radians(20.0 - 9.0), 1e-9);
    EXPECT_NEAR(bendFor(top, ViewMode::BirdsEye).angleRad, glm::radians(90.0 - 9.0), 1e-9);
    // Pedestrian: the arc's end sits on the top edge of the view.
    const Camera street = Camera::lookAt(glm::dvec3(0.0), 250.0, 10.0, 0.0);
    const Bend ped = bendFor(street, ViewMode::Pedestrian);
    const CurvePoint end = bendCurve(ped, ped.s0M + ped.radiusM * ped.angleRad);
    const double elevation = glm::degrees(std::atan2(end.c.y - street.eyeEnu.z, end.c.x));
    EXPECT_NEAR(elevation, 22.5 - 10.0, 1e-6);
    EXPECT_NEAR(bendFor(top, ViewMode::Pedestrian).angleRad, 0.0, 1e-9);
    EXPECT_FALSE(bendFor(low, ViewMode::Perspective).active());
    EXPECT_NEAR(bendFor(low, ViewMode::BirdsEye).s0M, 500.0 * std::cos(glm::radians(20.0)), 1e-6);
    const Bend a = bendFor(low, ViewMode::BirdsEye), b = bendFor(low, ViewMode::Pedestrian);
    EXPECT_NEAR(mixBends(a, b, 0.0).angleRad, a.angleRad, 1e-12);
    EXPECT_NEAR(mixBends(a, b, 1.0).angleRad, b.angleRad, 1e-12);
    // sigma*alpha blends from -11 to +60 deg: the switch passes through the flat view.
    const double flatAt = 11.0 / 71.0;
    EXPECT_NEAR(mixBends(a, b, flatAt).angleRad, 0.0, 1e-9);
    EXPECT_NEAR(mixBends(a, b, 0.5 * flatAt).angleRad, glm::radians(5.5), 1e-9);
    EXPECT_EQ(mixBends(a, b, 0.5 * flatAt).sigma, -1.0);
}

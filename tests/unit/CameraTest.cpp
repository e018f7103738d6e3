// SPDX-License-Identifier: MIT
#include <loamap/Camera.h>

#include <gtest/gtest.h>

using namespace loamap;

TEST(CameraTest, LookAtPlacesEyeByPitchHeadingAndDistance) {
    const Camera north = Camera::lookAt(glm::dvec3(0.0), 100.0, 0.0, 0.0);
    EXPECT_NEAR(north.eyeEnu.x, 0.0, 1e-9);
    EXPECT_NEAR(north.eyeEnu.y, -100.0, 1e-9); // looking north from the south
    EXPECT_NEAR(north.eyeEnu.z, 0.0, 1e-9);

    const Camera east = Camera::lookAt(glm::dvec3(10.0, 20.0, 0.0), 50.0, 90.0, 90.0);
    EXPECT_NEAR(east.eyeEnu.z, 50.0, 1e-9); // straight down
    EXPECT_NEAR(east.eyeEnu.x, 10.0, 1e-6);
    // Straight down with heading east: east is "up" on screen.
    EXPECT_NEAR(east.upEnu.x, 1.0, 1e-9);
}

TEST(CameraTest, TargetProjectsToImageCentre) {
    const Camera c = Camera::lookAt(glm::dvec3(5.0, 7.0, 0.0), 300.0, 40.0, 123.0);
    const glm::dvec3 p = c.projectToPixel(glm::dvec3(5.0, 7.0, 0.0), 640, 480);
    EXPECT_NEAR(p.x, 320.0, 1e-6);
    EXPECT_NEAR(p.y, 240.0, 1e-6);
    EXPECT_GT(p.z, -1.0);
    EXPECT_LT(p.z, 1.0);
}

TEST(CameraTest, HigherPointsProjectHigherOnScreen) {
    const Camera c = Camera::lookAt(glm::dvec3(0.0), 100.0, 20.0, 0.0);
    const double low = c.projectToPixel(glm::dvec3(0.0, 0.0, 0.0), 100, 100).y;
    const double high = c.projectToPixel(glm::dvec3(0.0, 0.0, 10.0), 100, 100).y;
    EXPECT_LT(high, low);
}

TEST(CameraTest, PointBehindCameraIsFlagged) {
    const Camera c = Camera::lookAt(glm::dvec3(0.0), 100.0, 0.0, 0.0);
    EXPECT_GT(c.projectToPixel(glm::dvec3(0.0, -500.0, 0.0), 100, 100).z, 1.0);
}

TEST(CameraTest, OrbitZoomTiltKeepTargetAndRoundTripParameters) {
    const Camera c = Camera::lookAt(glm::dvec3(10.0, -5.0, 0.0), 400.0, 35.0, 20.0);
    EXPECT_NEAR(c.distanceM(), 400.0, 1e-9);
    EXPECT_NEAR(c.pitchDeg(), 35.0, 1e-9);
    EXPECT_NEAR(c.headingDeg(), 20.0, 1e-9);
    const Camera o = c.orbit(90.0);
    EXPECT_NEAR(o.headingDeg(), 110.0, 1e-9);
    EXPECT_NEAR(glm::distance(o.targetEnu, c.targetEnu), 0.0, 1e-12);
    EXPECT_NEAR(c.zoom(0.5).distanceM(), 200.0, 1e-9);
    EXPECT_NEAR(c.tilt(100.0).pitchDeg(), 90.0, 1e-6);
    EXPECT_NEAR(Camera::lookAt(glm::dvec3(0.0), 100.0, 90.0, 45.0).headingDeg(), 45.0, 1e-6);
}

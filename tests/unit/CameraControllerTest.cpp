// SPDX-License-Identifier: MIT
// The camera controller without GL: pans hold the ground point under the finger
// (flat, bent, raised), zooms hold the point under the cursor, flings decay, flights ease,
// tours loop and stop on input, limits hold.
#include <loamap/CameraController.h>
#include <loamap/NonLinearView.h>

#include <gtest/gtest.h>

#include <cmath>

namespace loamap {
namespace {

constexpr glm::ivec2 kViewport{800, 600};

CameraController makeController(OrbitView v = {{100.0, 200.0, 0.0}, 600.0, 50.0, 30.0}) {
    CameraController c(v);
    c.setViewport(kViewport.x, kViewport.y);
    return c;
}

double pixelError(const ViewProbe &probe, const CameraController &c, glm::dvec3 p, glm::dvec2 px) {
    return glm::length(glm::dvec2(probe.toScreen(c.camera(), p, kViewport)) - px);
}

// A probe that bends the scene like the bird's-eye view and lifts the ground to 35 m.
class BentProbe : public ViewProbe {
  public:
    glm::dvec3 toScreen(const Camera &camera, glm::dvec3 p, glm::ivec2 vp) const override {
        return camera.projectToPixel(bendPoint(bendFor(camera, ViewMode::BirdsEye), p), vp.x, vp.y);
    }
    std::optional<glm::dvec3> surfaceAt(const Camera &camera, glm::dvec2 px,
                                        glm::ivec2 vp) const override {
        return solveOnPlane(*this, camera, px, vp, 35.0);
    }
};

TEST(CameraControllerTest, RayOnPlaneInvertsTheProjection) {
    const CameraController c = makeController();
    const ViewProbe flat;
    for (glm::dvec2 px : {glm::dvec2(400, 300), glm::dvec2(10, 590), glm::dvec2(790, 200)}) {
        const auto p = rayOnPlane(c.camera(), px, kViewport, 12.0);
        ASSERT_TRUE(p);
        EXPECT_NEAR(p->z, 12.0, 1e-6);
        EXPECT_LT(pixelError(flat, c, *p, px), 1e-3);
    }
    // Above the horizon of a low camera: no ground.
    const CameraController low = makeController({{0, 0, 0}, 300.0, 5.0, 0.0});
    EXPECT_FALSE(rayOnPlane(low.camera(), {400, 2}, kViewport, 0.0));
}

TEST(CameraControllerTest, PanKeepsTheGroundPointUnderTheFinger) {
    CameraController c = makeController();
    const ViewProbe flat;
    const glm::dvec2 start(300, 350);
    const glm::dvec3 ground = *rayOnPlane(c.camera(), start, kViewport, 0.0);
    c.panBegin(start);
    for (int i = 1; i <= 10; ++i) {
        const glm::dvec2 px = start + glm::dvec2(25.0 * i, -12.0 * i);
        c.panMove(px);
        c.update(1.0 / 60.0);
        EXPECT_LT(pixelError(flat, c, ground, px), 0.5) << "step " << i;
    }
    c.panEnd();
    EXPECT_EQ(c.view().distanceM, 600.0);
    EXPECT_EQ(c.view().pitchDeg, 50.0);
}

TEST(CameraControllerTest, PanHoldsThroughABendAndOnRaisedGround) {
    CameraController c = makeController({{0, 0, 0}, 900.0, 35.0, 0.0});
    const BentProbe bent;
    c.setProbe(&bent);
    const glm::dvec2 start(420, 250);
    const auto ground = bent.surfaceAt(c.camera(), start, kViewport);
    ASSERT_TRUE(ground);
    EXPECT_LT(pixelError(bent, c, *ground, start), 0.5);
    // A flat-ground controller would lose this point: the bend moves it.
    EXPECT_GT(glm::distance(*ground, *rayOnPlane(c.camera(), start, kViewport, 35.0)), 1.0);
    c.panBegin(start);
    const glm::dvec2 end(300, 420);
    for (int i = 1; i <= 8; ++i)
        c.panMove(glm::mix(start, end, i / 8.0));
    EXPECT_LT(pixelError(bent, c, *ground, end), 0.5);
}

TEST(CameraControllerTest, ZoomKeepsThePointUnderTheCursor) {
    CameraController c = makeController();
    const ViewProbe flat;
    const glm::dvec2 cursor(650, 180);
    const glm::dvec3 ground = *rayOnPlane(c.camera(), cursor, kViewport, 0.0);
    c.zoomAt(cursor, 1.25);
    EXPECT_NEAR(c.view().distanceM, 480.0, 1e-9);
    EXPECT_LT(pixelError(flat, c, ground, cursor), 0.5);
    c.zoomAt(cursor, 1.0 / 1.25);
    c.zoomAt(cursor, 1.0 / 1.25);
    EXPECT_NEAR(c.view().distanceM, 750.0, 1e-9);
    EXPECT_LT(pixelError(flat, c, ground, cursor), 0.5);
}

TEST(CameraControllerTest, LimitsHold) {
    CameraLimits limits;
    limits.minDistanceM = 100.0;
    limits.maxDistanceM = 2000.0;
    limits.minPitchDeg = 20.0;
    limits.maxPitchDeg = 80.0;
    limits.lookAtBoundsM = std::array<double, 4>{-500.0, -500.0, 500.0, 500.0};
    CameraController c({{0, 0, 0}, 500.0, 45.0, 0.0}, limits);
    c.setViewport(kViewport.x, kViewport.y);
    for (int i = 0; i < 40; ++i)
        c.zoomAt({400, 300}, 1.5);
    EXPECT_DOUBLE_EQ(c.view().distanceM, 100.0);
    for (int i = 0; i < 40; ++i)
        c.zoomAt({400, 300}, 0.5);
    EXPECT_DOUBLE_EQ(c.view().distanceM, 2000.0);
    c.tilt(90.0);
    EXPECT_DOUBLE_EQ(c.view().pitchDeg, 80.0);
    c.tilt(-200.0);
    EXPECT_DOUBLE_EQ(c.view().pitchDeg, 20.0);
    c.rotate(-30.0);
    EXPECT_DOUBLE_EQ(c.view().headingDeg, 330.0);
    c.setView({{9000.0, -9000.0, 0.0}, 1e9, std::nan(""), 725.0});
    EXPECT_EQ(c.view().lookAtM, glm::dvec3(500.0, -500.0, 0.0));
    EXPECT_DOUBLE_EQ(c.view().distanceM, 2000.0);
    EXPECT_DOUBLE_EQ(c.view().pitchDeg, 80.0);
    EXPECT_DOUBLE_EQ(c.view().headingDeg, 5.0);
}

TEST(CameraControllerTest, AFlingDecaysAndStops) {
    CameraController c = makeController();
    c.panBegin({400, 300});
    for (int i = 1; i <= 6; ++i) {
        c.update(1.0 / 60.0);
        c.panMove({400.0 - 20.0 * i, 300.0});
    }
    c.panEnd();
    ASSERT_TRUE(c.flinging());
    double lastStep = 1e300;
    glm::dvec3 last = c.view().lookAtM;
    int frames = 0;
    while (c.update(1.0 / 60.0) && frames < 600) {
        const double step = glm::distance(last, c.view().lookAtM);
        EXPECT_LE(step, lastStep + 1e-9) << "frame " << frames;
        lastStep = step;
        last = c.view().lookAtM;
        ++frames;
    }
    EXPECT_FALSE(c.flinging());
    EXPECT_GT(frames, 10);  // it glided
    EXPECT_LT(frames, 300); // and stopped within 5 s
    // A finger that stopped before lifting does not fling.
    c.panBegin({400, 300});
    c.panMove({350, 300});
    for (int i = 0; i < 12; ++i)
        c.update(1.0 / 60.0);
    c.panEnd();
    EXPECT_FALSE(c.flinging());
}

TEST(CameraControllerTest, FlightEasesToItsTarget) {
    CameraController c = makeController();
    const OrbitView target{{900.0, -400.0, 0.0}, 300.0, 70.0, 330.0};
    c.flyTo(target, 2.0);
    double lastT = 0.0;
    for (int i = 0; i < 119; ++i) {
        ASSERT_TRUE(c.update(1.0 / 60.0));
        const double t = glm::distance(glm::dvec2(c.view().lookAtM), glm::dvec2(100, 200));
        EXPECT_GE(t, lastT - 1e-9);
        lastT = t;
    }
    c.update(1.0 / 30.0);
    EXPECT_FALSE(c.moving());
    EXPECT_LT(glm::distance(c.view().lookAtM, target.lookAtM), 1e-6);
    EXPECT_NEAR(c.view().distanceM, 300.0, 1e-6);
    EXPECT_NEAR(c.view().headingDeg, 330.0, 1e-6); // the short way round: through 0
}

TEST(CameraControllerTest, ATourLoopsItsStopsAndInputStopsIt) {
    CameraController c = makeController();
    const std::vector<OrbitView> stops{{{0, 0, 0}, 400.0, 40.0, 0.0},
                                       {{800, 0, 0}, 400.0, 40.0, 0.0}};
    c.startTour(stops, {1.0, 1.0, 10.0});
    int visitsA = 0, visitsB = 0;
    bool nearA = false, nearB = false;
    for (int i = 0; i < 60 * 9; ++i) {
        ASSERT_TRUE(c.update(1.0 / 60.0));
        const glm::dvec2 at(c.view().lookAtM);
        const bool a = glm::length(at) < 1.0, b = glm::distance(at, glm::dvec2(800, 0)) < 1.0;
        visitsA += a && !nearA;
        visitsB += b && !nearB;
        nearA = a;
        nearB = b;
    }
    EXPECT_GE(visitsA, 2);
    EXPECT_GE(visitsB, 2);
    c.panBegin({400, 300}); // a touch
    EXPECT_FALSE(c.touring());
    c.panEnd();
    EXPECT_FALSE(c.update(1.0 / 60.0));
}

TEST(CameraControllerTest, FollowKeepsThePositionAtItsScreenPointCourseUp) {
    CameraController c;
    c.setViewport(800, 600);
    FollowOptions o;
    o.mode = FollowMode::CourseUp;
    c.setFollow(o);
    EXPECT_FALSE(c.following()) << "no position yet";
    const ViewProbe flat;
    const glm::dvec2 want(0.5 * 800, 0.7 * 600);
    double worstPx = 0.0;
    for (int frame = 0; frame < 60 * 10; ++frame) { // east at 14 m/s for 10 s
        const double t = frame / 60.0;
        const glm::dvec3 p(14.0 * t, 0.0, 0.0);
        c.setFollowTarget(p, 90.0, 14.0);
        EXPECT_TRUE(c.update(1.0 / 60.0));
        const glm::dvec3 px = flat.toScreen(c.camera(), p, {800, 600});
        if (t > 1.0) worstPx = std::max(worstPx, glm::distance(glm::dvec2(px), want));
    }
    EXPECT_LE(worstPx, 12.0);
    EXPECT_NEAR(c.view().headingDeg, 90.0, 1.0) << "course up: facing east";
    EXPECT_NEAR(c.view().distanceM, o.distanceM * (1.0 + 14.0 / kFollowZoomSpeedMps), 5.0)
        << "zoomed out with speed";
    // Ahead of the position is higher on screen (further up the view).
    const glm::dvec3 ahead = flat.toScreen(c.camera(), {14.0 * 10 + 100.0, 0.0, 0.0}, {800, 600});
    EXPECT_LT(ahead.y, want.y);
    // A gesture leaves follow mode; recenter returns to it.
    c.rotate(30.0);
    EXPECT_FALSE(c.following());
    const double turned = c.view().headingDeg;
    c.setFollowTarget({14.0 * 10, 0.0, 0.0}, 90.0, 14.0);
    c.update(1.0);
    EXPECT_NEAR(c.view().headingDeg, turned, 1e-9) << "not following after the gesture";
    c.recenter();
    EXPECT_TRUE(c.following());
    for (int k = 0; k < 120; ++k)
        c.update(1.0 / 60.0);
    EXPECT_NEAR(c.view().headingDeg, 90.0, 2.0);
}

TEST(CameraControllerTest, FollowNorthUpAndAtRest) {
    CameraController c;
    c.setViewport(640, 480);
    c.rotate(120.0);
    FollowOptions o;
    o.mode = FollowMode::NorthUp;
    o.distanceM = 300.0;
    c.setFollow(o);
    c.setFollowTarget({50.0, 80.0, 0.0}, 45.0, 0.0);
    for (int k = 0; k < 60 * 5; ++k)
        c.update(1.0 / 60.0);
    EXPECT_NEAR(std::remainder(c.view().headingDeg, 360.0), 0.0, 0.5);
    EXPECT_NEAR(c.view().distanceM, 300.0, 1.0);
    const glm::dvec3 px = ViewProbe().toScreen(c.camera(), {50.0, 80.0, 0.0}, {640, 480});
    EXPECT_NEAR(px.x, 320.0, 1.0);
    EXPECT_NEAR(px.y, 0.7 * 480, 1.0);
    o.mode = FollowMode::Off;
    c.setFollow(o);
    EXPECT_FALSE(c.following());
    EXPECT_FALSE(c.moving());
}

} // namespace
} // namespace loamap

// SPDX-License-Identifier: MIT
// The shown position between GPS fixes and the progress along a route: 1 Hz fixes with
// ±5 m noise at walking and city-driving speeds, staleness, headings from movement, the
// route matched in order, the next maneuver, off-route after three fixes.
#include "nav/LocationTrack.h"
#include "nav/RouteTrack.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace loamap;

namespace {

// A drive east along y = 0 at `speed`, a fix a second with uniform noise of ±noiseM.
struct Drive {
    double speed, noiseM;
    std::mt19937 rng{7};
    glm::dvec2 truth(double t) const { return {speed * t, 0.0}; }
    std::pair<glm::dvec2, Location> fixAt(double t) {
        std::uniform_real_distribution<double> u(-noiseM, noiseM);
        Location l;
        l.headingDeg = 90.0, l.speedMps = speed, l.accuracyM = noiseM, l.timeS = t;
        return {truth(t) + glm::dvec2(u(rng), u(rng)), l};
    }
};

} // namespace

TEST(NavigationTest, TheShownPositionNeverJumpsAndFollowsTheFixes) {
    for (const double speed : {1.4, 14.0}) { // walking, city driving
        SCOPED_TRACE(speed);
        Drive drive{speed, 5.0};
        LocationTrack track;
        glm::dvec2 last(0.0);
        double worstStep = 0.0, worstError = 0.0;
        for (int frame = 0; frame <= 60 * 30; ++frame) { // 30 s at 60 fps
            const double t = frame / 60.0;
            if (frame % 60 == 0) {
                const auto [p, fix] = drive.fixAt(t);
                track.fix(p, fix);
            }
            const ShownLocation s = track.at(t);
            ASSERT_TRUE(s.valid);
            EXPECT_FALSE(s.stale);
            if (frame > 0) worstStep = std::max(worstStep, glm::distance(s.positionM, last));
            if (t > 1.0)
                worstError = std::max(worstError, glm::distance(s.positionM, drive.truth(t)));
            last = s.positionM;
        }
        EXPECT_LE(worstStep, 1.0) << "no jump of more than a metre per frame";
        EXPECT_LE(worstError, 12.0) << "within the noise of the truth";
    }
}

TEST(NavigationTest, StaleFixesAndHeadingsFromMovement) {
    LocationTrack track;
    Location l;
    l.timeS = 0.0; // no heading, no speed: a dot where it is
    track.fix({0.0, 0.0}, l);
    EXPECT_TRUE(std::isnan(track.at(0.5).headingDeg));
    l.timeS = 1.0;
    track.fix({0.0, 10.0}, l); // 10 m north
    EXPECT_NEAR(track.at(1.0).headingDeg, 0.0, 1e-9);
    l.timeS = 2.0;
    track.fix({10.0, 10.0}, l); // east
    EXPECT_NEAR(track.at(2.0).headingDeg, 90.0, 1e-9);
    EXPECT_FALSE(track.at(2.0 + kLocationStaleS - 0.1).stale);
    EXPECT_TRUE(track.at(2.0 + kLocationStaleS + 0.1).stale);
    // Without speed nothing is predicted; a far fix (a tunnel's end) is shown at once.
    l.timeS = 3.0;
    track.fix({5000.0, 10.0}, l);
    EXPECT_NEAR(track.at(3.0).positionM.x, 5000.0, 1e-9);
    track.clear();
    EXPECT_FALSE(track.at(3.0).valid);
}

TEST(NavigationTest, PredictionStopsAfterTwoSecondsWithoutFixes) {
    LocationTrack track;
    Location l;
    l.headingDeg = 0.0, l.speedMps = 10.0, l.timeS = 0.0;
    track.fix({0.0, 0.0}, l);
    EXPECT_NEAR(track.at(1.0).positionM.y, 10.0, 1e-9);
    EXPECT_NEAR(track.at(10.0).positionM.y, 10.0 * kLocationPredictS, 1e-9);
}

namespace {

// An L: 600 m east, then 400 m north, with a turn maneuver at the corner.
RouteTrack lRoute() {
    RouteTrack r;
    const std::vector<glm::dvec2> pts = {{0, 0}, {300, 0}, {600, 0}, {600, 200}, {600, 400}};
    std::vector<Maneuver> m(3);
    m[0].type = ManeuverType::Depart, m[0].point = 0;
    m[1].type = ManeuverType::Turn, m[1].point = 2, m[1].modifier = ManeuverModifier::Left;
    m[2].type = ManeuverType::Arrive, m[2].point = 4;
    r.setRoute(pts, m);
    return r;
}

} // namespace

TEST(NavigationTest, ProgressAlongTheRouteAndTheNextManeuver) {
    RouteTrack r = lRoute();
    EXPECT_FALSE(r.progress().valid);
    r.fix({100.0, 4.0}, 5.0);
    RouteProgress p = r.progress();
    ASSERT_TRUE(p.valid);
    EXPECT_NEAR(p.travelledM, 100.0, 1e-9);
    EXPECT_NEAR(p.remainingM, 900.0, 1e-9);
    EXPECT_EQ(p.nextManeuver, 1);
    EXPECT_NEAR(p.toNextM, 500.0, 1e-9);
    EXPECT_FALSE(p.offRoute);
    r.fix({603.0, 150.0}, 5.0); // past the corner
    p = r.progress();
    EXPECT_NEAR(p.travelledM, 750.0, 1e-9);
    EXPECT_EQ(p.nextManeuver, 2) << "arrive next";
    EXPECT_NEAR(p.toNextM, 250.0, 1e-9);
}

TEST(NavigationTest, OffRouteAfterThreeFixesBeyondTheToleranceAndBack) {
    RouteTrack r = lRoute();
    r.fix({200.0, 0.0}, 5.0);
    for (int k = 0; k < 2; ++k) {
        r.fix({250.0 + 10 * k, 100.0}, 5.0);
        EXPECT_FALSE(r.progress().offRoute) << "one or two fixes off are noise";
    }
    r.fix({270.0, 100.0}, 5.0);
    EXPECT_TRUE(r.progress().offRoute);
    EXPECT_NEAR(r.progress().travelledM, 200.0, 1e-9) << "progress stays at the last match";
    // A poor fix's tolerance grows with its accuracy: 100 m off at ±60 m accuracy is on route.
    r.fix({280.0, 100.0}, 60.0);
    EXPECT_FALSE(r.progress().offRoute);
    r.fix({300.0, 2.0}, 5.0);
    EXPECT_FALSE(r.progress().offRoute);
    EXPECT_NEAR(r.progress().travelledM, 300.0, 1e-9);
}

TEST(NavigationTest, ARoutePassingAStreetTwiceIsFollowedInOrder) {
    // Out 500 m east and back on the same street: a fix at x = 100 on the way back is at 900 m.
    RouteTrack r;
    r.setRoute(std::vector<glm::dvec2>{{0, 0}, {500, 0}, {0, 1}}, {});
    for (double x = 0; x <= 500; x += 50)
        r.fix({x, 0.0}, 5.0);
    for (double x = 450; x >= 100; x -= 50)
        r.fix({x, 1.0}, 5.0);
    EXPECT_NEAR(r.progress().travelledM, 900.0, 1.0);
}

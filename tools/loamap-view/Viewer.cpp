// SPDX-License-Identifier: MIT
#include "Viewer.h"

#include <loamap/Names.h>
#include <loamap/pack/Format.h>
#include <loamap/testing/GlFrame.h>
#include <loamap/testing/RendererInspector.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

using loamap::testing::inspect;
using loamap::testing::RendererInspector;

namespace loamap::view {

namespace {

constexpr double kClickSlopPx = 4.0;    // a press that moves less is a click
constexpr double kWheelStep = 1.2;      // distance factor per wheel click
constexpr double kRotateDegPerPx = 0.3; // right-drag, horizontal
constexpr double kTiltDegPerPx = 0.2;   // right-drag, vertical
constexpr double kHomeFlightS = 1.5;

std::string lower(std::string s) {
    for (char &c : s)
        c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

} // namespace

Viewer::Viewer(std::unique_ptr<MapRenderer> map, const OrbitView &home,
               const ViewerOptions &options)
    : mMap(std::move(map)), mOptions(options) {
    const auto &b = mMap->manifest().origin.boundsM;
    const double extent = std::max({b[2] - b[0], b[3] - b[1], 100.0});
    CameraLimits limits;
    limits.minDistanceM = 20.0;
    limits.maxDistanceM = std::max(pack::kReachExtents * extent, home.distanceM);
    limits.minPitchDeg = 5.0;
    limits.lookAtBoundsM = std::array<double, 4>{b[0], b[1], b[2], b[3]};
    mController = CameraController(home, limits);
    mController.setProbe(&mMap->viewProbe());
    if (options.hud) {
        auto hud = Hud::create();
        if (hud)
            mHud = std::move(*hud);
        else
            std::fprintf(stderr, "loamap-view: warning: no HUD: %s\n",
                         hud.error().describe().c_str());
    }
    mMap->update(mController.camera(), mClockS);
}

void Viewer::resize(int width, int height, double pixelRatio) {
    mWidth = std::max(1, width);
    mHeight = std::max(1, height);
    mController.setViewport(mWidth, mHeight);
    MapOptions o = mMap->options();
    o.labels.devicePixelRatio = float(std::clamp(pixelRatio, 0.5, 8.0));
    (void)mMap->setOptions(o); // a valid ratio: cannot fail
}

void Viewer::input() {
    mIdleS = 0.0;
    mHomed = mToured = false;
    mController.stop();
}

void Viewer::pointerDown(glm::dvec2 px, bool right) {
    input();
    mDown = mLast = px;
    mRight = right;
    mDragged = false;
}

void Viewer::pointerMove(glm::dvec2 px) {
    if (!mDown) return;
    input();
    if (!mDragged && glm::distance(px, *mDown) < kClickSlopPx) return;
    if (!mDragged && !mRight) mController.panBegin(*mDown);
    mDragged = true;
    if (mRight) {
        mController.rotate((px.x - mLast->x) * kRotateDegPerPx);
        mController.tilt((px.y - mLast->y) * kTiltDegPerPx);
    } else {
        mController.panMove(px);
    }
    mLast = px;
}

void Viewer::pointerUp(glm::dvec2 px) {
    if (!mDown) return;
    mIdleS = 0.0;
    if (!mDragged && !mRight)
        click(px);
    else if (!mRight)
        mController.panEnd(); // a fling when still moving
    mDown.reset();
    mLast.reset();
}

void Viewer::wheel(glm::dvec2 px, double clicks) {
    input();
    mController.zoomAt(px, std::pow(kWheelStep, clicks));
}

void Viewer::pinch(glm::dvec2 px, double factor) {
    input();
    if (factor > 0.0) mController.zoomAt(px, factor);
}

void Viewer::twist(double deg) {
    input();
    mController.rotate(deg);
}

void Viewer::tilt(double deg) {
    input();
    mController.tilt(deg);
}

const PickResult &Viewer::click(glm::dvec2 px) {
    input();
    mMap->setCamera(mController.camera());
    PickResult r;
    r.id = mMap->pick(int(px.x), int(px.y), mWidth, mHeight);
    if (const pack::Feature *it = pack::findFeature(mMap->manifest(), r.id); r.id != 0 && it) {
        r.name = it->name;
        r.kind = std::string(featureKindName(*it));
        r.osmId = it->osmId;
    }
    std::printf("pick %.0f,%.0f: id %u %s%s%s osm %lld\n", px.x, px.y, r.id, r.kind.c_str(),
                r.name.empty() ? "" : " ", r.name.c_str(), static_cast<long long>(r.osmId));
    mPick = r;
    return *mPick;
}

bool Viewer::key(const std::string &nameIn) {
    const std::string name = lower(nameIn);
    input();
    MapOptions o = mMap->options();
    if (name == "1" || name == "2" || name == "3") {
        o.view.mode = name == "1"   ? ViewMode::Perspective
                      : name == "2" ? ViewMode::BirdsEye
                                    : ViewMode::Pedestrian;
    } else if (name == "l") {
        o.landmarks.enabled = !o.landmarks.enabled;
    } else if (name == "t") {
        o.terrain.mode =
            o.terrain.mode == TerrainMode::Smooth ? TerrainMode::Stepped : TerrainMode::Smooth;
    } else if (name == "+" || name == "plus" || name == "=" || name == "-" || name == "minus") {
        const bool more = name == "+" || name == "plus" || name == "=";
        o.terrain.levels = std::clamp(more ? o.terrain.levels + std::max(1, o.terrain.levels / 4)
                                           : o.terrain.levels - std::max(1, o.terrain.levels / 5),
                                      2, 200);
    } else if (name == "v") {
        o.loa.transition = o.loa.transition == TransitionMode::Alpha ? TransitionMode::Vertical
                                                                     : TransitionMode::Alpha;
    } else if (name == "h") {
        mController.flyTo(mController.home(), kHomeFlightS);
        return true;
    } else if (name == "f") {
        if (onFullscreen) onFullscreen();
        return true;
    } else if (name == "esc" || name == "escape" || name == "q") {
        mQuit = true;
        return true;
    } else {
        return false;
    }
    (void)mMap->setOptions(o); // each change above stays within the validated ranges
    return true;
}

std::vector<OrbitView> Viewer::tourStops() const {
    // The most important landmarks (weight), at most 8, visited nearest first from home.
    std::vector<const pack::Landmark *> ls;
    for (const pack::Landmark &l : mMap->manifest().landmarks)
        ls.push_back(&l);
    std::sort(ls.begin(), ls.end(), [](auto *a, auto *b) { return a->weight > b->weight; });
    if (ls.size() > 8) ls.resize(8);
    std::vector<OrbitView> stops;
    glm::dvec2 at(mController.home().lookAtM);
    while (!ls.empty()) {
        auto nearest = std::min_element(ls.begin(), ls.end(), [&](auto *a, auto *b) {
            return glm::distance(at, glm::dvec2(a->centroidM[0], a->centroidM[1])) <
                   glm::distance(at, glm::dvec2(b->centroidM[0], b->centroidM[1]));
        });
        const pack::Landmark &l = **nearest;
        at = glm::dvec2(l.centroidM[0], l.centroidM[1]);
        const double d = std::max(300.0, 6.0 * l.radiusM + 3.0 * l.heightM);
        const pack::Feature *f = pack::findFeature(mMap->manifest(), l.featureId);
        const double ground = f ? f->baseM : 0.0;
        stops.push_back({glm::dvec3(at, ground), d, 35.0, 0.0});
        ls.erase(nearest);
    }
    if (stops.empty()) stops.push_back(mController.home());
    return stops;
}

FollowMode followModeOf(const std::string &name) {
    return name == "north-up"    ? FollowMode::NorthUp
           : name == "course-up" ? FollowMode::CourseUp
                                 : FollowMode::Off;
}

void Viewer::setTrace(std::vector<TraceFix> fixes, double speed) {
    mTrace = std::move(fixes);
    mTraceNext = 0;
    mTraceStartS = mClockS;
    mTraceSpeed = speed > 0.0 ? speed : 1.0;
}

Result<void> Viewer::setLocation(double latDeg, double lonDeg, double headingDeg,
                                 double accuracyM) {
    Location fix;
    fix.latDeg = latDeg, fix.lonDeg = lonDeg, fix.headingDeg = headingDeg;
    fix.accuracyM = accuracyM, fix.timeS = mClockS;
    return mMap->setLocation(fix);
}

void Viewer::setFollow(FollowMode mode) {
    if (mode != FollowMode::Off && !mDetailLens) { // full detail around and ahead of the user
        GeneralizationLens here;
        here.anchor = LensAnchor::Location;
        here.radiusM = kFollowLensRadiusM;
        here.offsetM = {0.0, 0.3 * kFollowLensRadiusM};
        here.priority = 500;
        if (auto id = mMap->addLens(here)) mDetailLens = *id;
    }
    FollowOptions o = mController.followOptions();
    o.mode = mode;
    if (mode != FollowMode::Off && mController.followOptions().mode == FollowMode::Off)
        o.distanceM = mController.view().distanceM, o.pitchDeg = mController.view().pitchDeg;
    mController.setFollow(o);
}

bool Viewer::advance(double dtS) {
    if (dtS > 0.0) {
        mClockS += dtS;
        // The trace's fixes that are due, then the follow camera's target.
        for (; mTraceNext < mTrace.size() &&
               mTrace[mTraceNext].timeS / mTraceSpeed <= mClockS - mTraceStartS;
             ++mTraceNext) {
            const TraceFix &t = mTrace[mTraceNext];
            Location fix;
            fix.latDeg = t.latDeg, fix.lonDeg = t.lonDeg, fix.headingDeg = t.headingDeg;
            fix.speedMps = t.speedMps * mTraceSpeed, fix.accuracyM = 5.0, fix.timeS = mClockS;
            (void)mMap->setLocation(fix); // the trace was checked when read
        }
        if (mController.followOptions().mode != FollowMode::Off) {
            mMap->update(mController.camera(), mClockS);
            const ShownLocation s = mMap->location();
            const RouteProgress p = mMap->routeProgress();
            if (s.valid)
                mController.setFollowTarget(
                    glm::dvec3(s.positionM, mMap->groundHeight(s.positionM)),
                    p.valid && !p.offRoute ? p.bearingDeg : s.headingDeg, s.speedMps);
        }
        const bool idle = !mDown;
        if (idle) mIdleS += dtS;
        if (idle && mOptions.homeAfterS > 0.0 && mIdleS >= mOptions.homeAfterS && !mHomed &&
            !mController.touring()) {
            mHomed = true;
            mController.flyTo(mController.home(), kHomeFlightS);
        }
        if (idle && mOptions.idleTourS > 0.0 && mIdleS >= mOptions.idleTourS && !mToured) {
            mToured = true;
            mController.startTour(tourStops(), mOptions.tour);
        }
        mController.update(dtS);
    }
    mMap->update(mController.camera(), mClockS);
    return mMap->needsFrame() || mController.moving();
}

FrameStats Viewer::render(bool finish) {
    const auto t0 = std::chrono::steady_clock::now();
    FrameStats st = mMap->render(mWidth, mHeight);
    drawHud();
    if (finish) testing::finishGl();
    mFrameMs.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    return st;
}

void Viewer::drawHud() {
    if (mHud) mHud->draw(hudText(), mWidth, mHeight, 2.0f);
}

double Viewer::fps() const {
    if (mFrameMs.empty()) return 0.0;
    const std::size_t n = std::min<std::size_t>(30, mFrameMs.size());
    double sum = 0.0;
    for (std::size_t i = mFrameMs.size() - n; i < mFrameMs.size(); ++i)
        sum += mFrameMs[i];
    return sum > 0.0 ? 1000.0 * double(n) / sum : 0.0;
}

std::vector<std::uint32_t> Viewer::currentLoas() const {
    std::vector<std::uint32_t> out;
    const float d = float(mController.view().distanceM);
    for (std::uint32_t i = 0; i < mMap->manifest().loas.size(); ++i)
        if (RendererInspector::contribution(inspect(*mMap).loaRange(i), d) > 0.01f)
            out.push_back(i);
    return out;
}

std::string Viewer::hudText() const {
    std::string loas;
    for (std::uint32_t l : currentLoas()) {
        if (!loas.empty()) loas.push_back(',');
        loas.append(std::to_string(l));
    }
    char line[256];
    std::snprintf(line, sizeof line, "%.0f fps  LOA %s  landmarks %zu  %s  %.0f m", fps(),
                  loas.c_str(), inspect(*mMap).activeLandmarks().size(),
                  std::string(nameOf(mMap->options().view.mode)).c_str(),
                  mController.view().distanceM);
    std::string text = line;
    if (const RouteProgress p = mMap->routeProgress(); p.valid && p.nextManeuver >= 0) {
        const Maneuver &m = mMap->maneuvers()[std::size_t(p.nextManeuver)];
        char next[512];
        std::snprintf(next, sizeof next, "\nin %.0f m: %s%s%s%s%s", p.toNextM,
                      maneuverTypeName(m.type), m.modifier == ManeuverModifier::None ? "" : " ",
                      maneuverModifierName(m.modifier),
                      m.street.empty() || m.type == ManeuverType::Arrive ? "" : " onto ",
                      m.type == ManeuverType::Arrive ? "" : m.street.c_str());
        text.append(next);
        if (p.offRoute) text.append("  (off the route)");
    }
    if (mPick && mPick->id != 0) {
        char pick[512];
        std::snprintf(pick, sizeof pick, "\n%s  %s  osm %lld",
                      mPick->name.empty() ? "(no name)" : mPick->name.c_str(), mPick->kind.c_str(),
                      static_cast<long long>(mPick->osmId));
        text.append(pick);
    }
    return text;
}

std::string Viewer::stateJson() const {
    const OrbitView &v = mController.view();
    nlohmann::json j{
        {"look_at_m", {v.lookAtM.x, v.lookAtM.y}},
        {"distance_m", v.distanceM},
        {"pitch_deg", v.pitchDeg},
        {"heading_deg", v.headingDeg},
        {"view", std::string(nameOf(mMap->options().view.mode))},
        {"fps", fps()},
        {"frames", framesRendered()},
        {"clock_s", mClockS},
        {"loas", currentLoas()},
        {"active_landmarks", inspect(*mMap).activeLandmarks().size()},
        {"landmarks_enabled", mMap->options().landmarks.enabled},
        {"terrain", std::string(nameOf(mMap->options().terrain.mode))},
        {"levels", mMap->options().terrain.levels},
        {"transition", std::string(nameOf(mMap->options().loa.transition))},
        {"touring", mController.touring()},
        {"flinging", mController.flinging()},
        {"pick", nullptr},
        {"follow",
         std::string(mController.followOptions().mode == FollowMode::Off       ? "off"
                     : mController.followOptions().mode == FollowMode::NorthUp ? "north-up"
                                                                               : "course-up")},
        {"puck_px", nullptr},
        {"route_progress", nullptr},
    };
    if (const ShownLocation s = mMap->location(); s.valid) {
        const glm::dvec3 px = mMap->viewProbe().toScreen(
            mController.camera(), glm::dvec3(s.positionM, mMap->groundHeight(s.positionM)),
            {mWidth, mHeight});
        if (px.z <= 1.0 && px.x >= 0 && px.y >= 0 && px.x < mWidth && px.y < mHeight)
            j["puck_px"] = {px.x, px.y};
    }
    if (const RouteProgress p = mMap->routeProgress(); p.valid)
        j["route_progress"] = {{"travelled_m", p.travelledM},
                               {"remaining_m", p.remainingM},
                               {"next_maneuver", p.nextManeuver},
                               {"to_next_m", p.toNextM},
                               {"off_route", p.offRoute}};
    if (mPick)
        j["pick"] = {{"id", mPick->id},
                     {"name", mPick->name},
                     {"kind", mPick->kind},
                     {"osm_id", mPick->osmId}};
    return j.dump(2);
}

} // namespace loamap::view

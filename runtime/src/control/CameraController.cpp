// SPDX-License-Identifier: MIT
#include <loamap/CameraController.h>

#include <algorithm>
#include <cmath>

namespace loamap {

namespace {

constexpr double kPi = 3.14159265358979323846;

double smootherstep(double t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }

double wrapDeg(double deg) {
    const double w = std::fmod(deg, 360.0);
    return w < 0.0 ? w + 360.0 : w;
}

// Solves the 2 x 2 system j * x = b; none when j is (nearly) singular.
std::optional<glm::dvec2> solve2(const glm::dmat2 &j, glm::dvec2 b) {
    const double det = glm::determinant(j);
    if (!(std::abs(det) > 1e-12)) return std::nullopt;
    return glm::inverse(j) * b;
}

// Newton's method on f(u) = screen(u) - px over a 2D unknown u; `screen` returns pixels (z > 1
// behind the eye), `stepM` the finite-difference step. Returns u once within a quarter pixel.
template <typename Screen>
std::optional<glm::dvec2> newton(Screen &&screen, glm::dvec2 u, glm::dvec2 px, double stepM,
                                 double maxMoveM) {
    for (int i = 0; i < 12; ++i) {
        const glm::dvec3 s = screen(u);
        if (s.z > 1.0) return std::nullopt;
        const glm::dvec2 err = px - glm::dvec2(s);
        if (glm::length(err) < 0.25) return u;
        const glm::dvec3 sx = screen(u + glm::dvec2(stepM, 0.0));
        const glm::dvec3 sy = screen(u + glm::dvec2(0.0, stepM));
        const glm::dmat2 j(glm::dvec2(sx - s) / stepM, glm::dvec2(sy - s) / stepM);
        auto du = solve2(j, err);
        if (!du) return std::nullopt;
        if (glm::length(*du) > maxMoveM) *du *= maxMoveM / glm::length(*du);
        u += *du;
    }
    const glm::dvec3 s = screen(u);
    if (s.z <= 1.0 && glm::length(px - glm::dvec2(s)) < 1.0) return u;
    return std::nullopt;
}

} // namespace

OrbitView OrbitView::of(const Camera &c) {
    return {c.targetEnu, c.distanceM(), c.pitchDeg(), wrapDeg(c.headingDeg())};
}

glm::dvec3 ViewProbe::toScreen(const Camera &camera, glm::dvec3 p, glm::ivec2 vp) const {
    return camera.projectToPixel(p, vp.x, vp.y);
}

std::optional<glm::dvec3> ViewProbe::surfaceAt(const Camera &camera, glm::dvec2 px,
                                               glm::ivec2 vp) const {
    return rayOnPlane(camera, px, vp, 0.0);
}

std::optional<glm::dvec3> rayOnPlane(const Camera &camera, glm::dvec2 px, glm::ivec2 vp,
                                     double zM) {
    const glm::dmat4 inv = glm::inverse(camera.viewProjection(double(vp.x) / vp.y));
    const glm::dvec2 ndc(px.x / vp.x * 2.0 - 1.0, 1.0 - px.y / vp.y * 2.0);
    const glm::dvec4 n = inv * glm::dvec4(ndc, -1.0, 1.0), f = inv * glm::dvec4(ndc, 1.0, 1.0);
    const glm::dvec3 a = glm::dvec3(n) / n.w, dir = glm::dvec3(f) / f.w - a;
    if (!(std::abs(dir.z) > 1e-12)) return std::nullopt;
    const double t = (zM - a.z) / dir.z;
    if (!(t > 0.0) || t > 1.0) return std::nullopt; // behind the eye or past the far plane
    return a + dir * t;
}

std::optional<glm::dvec3> solveOnPlane(const ViewProbe &probe, const Camera &camera, glm::dvec2 px,
                                       glm::ivec2 vp, double zM) {
    const auto start = rayOnPlane(camera, px, vp, zM);
    if (!start) return std::nullopt;
    const double range = glm::distance(camera.eyeEnu, *start);
    const auto xy =
        newton([&](glm::dvec2 u) { return probe.toScreen(camera, glm::dvec3(u, zM), vp); },
               glm::dvec2(*start), px, std::max(0.01, range * 1e-4), std::max(10.0, range));
    if (!xy) return std::nullopt;
    return glm::dvec3(*xy, zM);
}

CameraController::CameraController(const OrbitView &home, const CameraLimits &limits)
    : mLimits(limits) {
    mView = mHome = clamped(home);
}

const ViewProbe &CameraController::probe() const { return mProbe ? *mProbe : mFlat; }

void CameraController::setViewport(int width, int height) {
    mViewport = {std::max(1, width), std::max(1, height)};
}

void CameraController::setLimits(const CameraLimits &limits) {
    mLimits = limits;
    mView = clamped(mView);
}

OrbitView CameraController::clamped(OrbitView v) const {
    const CameraLimits &l = mLimits;
    v.distanceM = std::clamp(std::isfinite(v.distanceM) ? v.distanceM : l.maxDistanceM,
                             l.minDistanceM, std::max(l.minDistanceM, l.maxDistanceM));
    v.pitchDeg = std::clamp(std::isfinite(v.pitchDeg) ? v.pitchDeg : l.maxPitchDeg, l.minPitchDeg,
                            std::max(l.minPitchDeg, l.maxPitchDeg));
    v.headingDeg = std::isfinite(v.headingDeg) ? wrapDeg(v.headingDeg) : 0.0;
    if (l.lookAtBoundsM) {
        const auto &b = *l.lookAtBoundsM;
        v.lookAtM.x = std::clamp(v.lookAtM.x, b[0], std::max(b[0], b[2]));
        v.lookAtM.y = std::clamp(v.lookAtM.y, b[1], std::max(b[1], b[3]));
    }
    return v;
}

void CameraController::setView(const OrbitView &view) {
    stop();
    mView = clamped(view);
}

void CameraController::stop() {
    mFlingVelocity = glm::dvec2(0.0);
    mFlight.reset();
    mTour.clear();
    mFollowing = false;
}

void CameraController::setFollow(const FollowOptions &options) {
    mFollowOptions = options;
    mFollowing = options.mode != FollowMode::Off;
    if (mFollowing) mFlingVelocity = glm::dvec2(0.0), mFlight.reset(), mTour.clear();
}

void CameraController::setFollowTarget(glm::dvec3 positionM, double headingDeg, double speedMps) {
    mFollowTarget = FollowTarget{positionM, headingDeg, std::isfinite(speedMps) ? speedMps : 0.0};
}

void CameraController::recenter() { setFollow(mFollowOptions); }

void CameraController::advanceFollow(double dtS) {
    const FollowOptions &o = mFollowOptions;
    const FollowTarget &t = *mFollowTarget;
    const double k = 1.0 - std::exp(-dtS / kFollowEaseS);
    double heading = mView.headingDeg;
    if (o.mode == FollowMode::NorthUp)
        heading = 0.0;
    else if (std::isfinite(t.headingDeg))
        heading = t.headingDeg;
    const double turn = std::fmod(heading - mView.headingDeg + 540.0, 360.0) - 180.0;
    mView.headingDeg += turn * k;
    const double zoom =
        std::min(1.0 + std::max(t.speedMps, 0.0) / kFollowZoomSpeedMps, kFollowMaxZoom);
    mView.distanceM =
        std::exp(glm::mix(std::log(mView.distanceM), std::log(o.distanceM * zoom), k));
    mView.pitchDeg = glm::mix(mView.pitchDeg, o.pitchDeg, k);
    mView = clamped(mView);
    // The position where it belongs on screen (through the probe: bend and terrain).
    holdUnder(t.positionM,
              glm::dvec2(o.screenPoint.x * mViewport.x, o.screenPoint.y * mViewport.y));
}

void CameraController::holdUnder(glm::dvec3 anchor, glm::dvec2 px) {
    const ViewProbe &p = probe();
    auto screen = [&](glm::dvec2 lookAt) {
        OrbitView v = mView;
        v.lookAtM = glm::dvec3(lookAt, v.lookAtM.z);
        return p.toScreen(v.camera(), anchor, mViewport);
    };
    const double d = mView.distanceM;
    if (auto at = newton(screen, glm::dvec2(mView.lookAtM), px, d * 1e-3, 2.0 * d))
        mView.lookAtM = glm::dvec3(*at, mView.lookAtM.z);
    mView = clamped(mView);
}

void CameraController::panBegin(glm::dvec2 px) {
    stop();
    mPanAnchor = probe().surfaceAt(mView.camera(), px, mViewport);
    if (!mPanAnchor) mPanAnchor = rayOnPlane(mView.camera(), px, mViewport, mView.lookAtM.z);
    mPanTrail.assign(1, {mTimeS, glm::dvec2(mView.lookAtM)});
}

void CameraController::panMove(glm::dvec2 px) {
    if (!mPanAnchor) return; // began on the sky: nothing to hold
    holdUnder(*mPanAnchor, px);
    mPanTrail.emplace_back(mTimeS, glm::dvec2(mView.lookAtM));
    while (mPanTrail.size() > 2 && mPanTrail[1].first < mTimeS - 0.1)
        mPanTrail.erase(mPanTrail.begin());
}

void CameraController::panEnd() {
    mFlingVelocity = glm::dvec2(0.0);
    if (mPanAnchor && mPanTrail.size() >= 2) {
        const auto &[t0, a] = mPanTrail.front();
        const auto &[t1, b] = mPanTrail.back();
        if (t1 >= mTimeS - 0.1 && t1 - t0 > 1e-6) {
            glm::dvec2 v = (b - a) / (t1 - t0);
            const double cap = 4.0 * mView.distanceM; // per second
            if (glm::length(v) > cap) v *= cap / glm::length(v);
            mFlingVelocity = v;
        }
    }
    mPanAnchor.reset();
    mPanTrail.clear();
}

void CameraController::zoomAt(glm::dvec2 px, double factor) {
    if (!(factor > 0.0) || !std::isfinite(factor)) return;
    stop();
    const auto anchor = probe().surfaceAt(mView.camera(), px, mViewport);
    mView.distanceM /= factor;
    mView = clamped(mView);
    if (anchor) holdUnder(*anchor, px);
}

void CameraController::rotate(double deltaHeadingDeg) {
    stop();
    mView.headingDeg += deltaHeadingDeg;
    mView = clamped(mView);
}

void CameraController::tilt(double deltaPitchDeg) {
    stop();
    mView.pitchDeg += deltaPitchDeg;
    mView = clamped(mView);
}

void CameraController::flyTo(const OrbitView &target, double seconds) {
    stop();
    mFlight = Flight{mView, clamped(target), mTimeS, std::max(seconds, 1e-3)};
}

void CameraController::startTour(std::vector<OrbitView> stops, const TourOptions &options) {
    stop();
    if (stops.empty()) return;
    for (OrbitView &s : stops)
        s = clamped(s);
    mTour = std::move(stops);
    mTourOptions = options;
    mTourStop = 0;
    mDwellLeftS = options.dwellSeconds;
    mFlight = Flight{mView, mTour[0], mTimeS, std::max(options.legSeconds, 1e-3)};
}

void CameraController::advanceTour(double dtS) {
    mView.headingDeg = wrapDeg(mView.headingDeg + mTourOptions.orbitDegPerS * dtS);
    mDwellLeftS -= dtS;
    if (mDwellLeftS > 0.0) return;
    mTourStop = (mTourStop + 1) % mTour.size();
    mDwellLeftS = mTourOptions.dwellSeconds;
    OrbitView next = mTour[mTourStop];
    next.headingDeg = mView.headingDeg; // keep turning the same way: no spin on arrival
    mFlight = Flight{mView, next, mTimeS, std::max(mTourOptions.legSeconds, 1e-3)};
}

bool CameraController::update(double dtS) {
    if (!(dtS > 0.0) || !std::isfinite(dtS)) return moving();
    mTimeS += dtS;
    if (mFlight) {
        const Flight &f = *mFlight;
        const double t = std::clamp((mTimeS - f.startS) / f.seconds, 0.0, 1.0);
        const double e = smootherstep(t);
        OrbitView v;
        v.lookAtM = glm::mix(f.from.lookAtM, f.to.lookAtM, e);
        const double far = std::max(f.from.distanceM, f.to.distanceM);
        const double rise = std::min(
            1.0, glm::distance(glm::dvec2(f.from.lookAtM), glm::dvec2(f.to.lookAtM)) / (2.0 * far));
        v.distanceM = std::exp(glm::mix(std::log(f.from.distanceM), std::log(f.to.distanceM), e)) *
                      (1.0 + rise * std::sin(kPi * e));
        v.pitchDeg = glm::mix(f.from.pitchDeg, f.to.pitchDeg, e);
        const double turn = std::fmod(f.to.headingDeg - f.from.headingDeg + 540.0, 360.0) - 180.0;
        v.headingDeg = f.from.headingDeg + turn * e;
        mView = clamped(v);
        if (t >= 1.0) mFlight.reset();
    } else if (flinging()) {
        const glm::dvec2 before(mView.lookAtM);
        mView.lookAtM += glm::dvec3(mFlingVelocity * dtS, 0.0);
        mView = clamped(mView);
        mFlingVelocity *= std::exp(-dtS / std::max(flingDecayS, 1e-3));
        // Stops below 5 px/s at the look-at, or against the bounds.
        const double pxPerM = mViewport.y / (2.0 * mView.distanceM *
                                             std::tan(glm::radians(mView.camera().fovYDeg) * 0.5));
        if (glm::length(mFlingVelocity) * pxPerM < 5.0 ||
            glm::distance(before, glm::dvec2(mView.lookAtM)) < 1e-9)
            mFlingVelocity = glm::dvec2(0.0);
    } else if (touring()) {
        advanceTour(dtS);
    } else if (following()) {
        advanceFollow(dtS);
    }
    return moving();
}

} // namespace loamap

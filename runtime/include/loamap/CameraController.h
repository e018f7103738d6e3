// SPDX-License-Identifier: MIT
#pragma once

#include <loamap/Camera.h>

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace loamap {

/** An orbit camera's parameters (Camera::lookAt's conventions). */
struct OrbitView {
    glm::dvec3 lookAtM{0.0};
    double distanceM = 500.0;
    double pitchDeg = 45.0;
    double headingDeg = 0.0;

    Camera camera() const { return Camera::lookAt(lookAtM, distanceM, pitchDeg, headingDeg); }
    static OrbitView of(const Camera &camera);
};

struct CameraLimits {
    double minDistanceM = 30.0;
    double maxDistanceM = 30000.0;
    double minPitchDeg = 5.0;
    double maxPitchDeg = 90.0;
    /** The look-at stays in x0, y0, x1, y1 (local metres); none: anywhere. */
    std::optional<std::array<double, 4>> lookAtBoundsM;
};

/**
 * What the controller needs to know of the scene: where a point is drawn and which surface
 * point is drawn under a pixel (window pixels, x right, y down, centres at .5). The base class
 * is flat ground at z = 0 seen through a plain perspective camera; MapRenderer::viewProbe()
 * adds the bend, the terrain and the features under the pixel.
 */
class ViewProbe {
  public:
    virtual ~ViewProbe() = default;
    /** x, y in pixels; z > 1 when the point is behind the camera. */
    virtual glm::dvec3 toScreen(const Camera &camera, glm::dvec3 pointM, glm::ivec2 viewport) const;
    /** The surface point under `px`; none where the pixel shows no ground (sky). */
    virtual std::optional<glm::dvec3> surfaceAt(const Camera &camera, glm::dvec2 px,
                                                glm::ivec2 viewport) const;
};

/** Where the ray through `px` meets the plane z = `zM` (none: parallel or behind the eye). */
std::optional<glm::dvec3> rayOnPlane(const Camera &camera, glm::dvec2 px, glm::ivec2 viewport,
                                     double zM);

/** The point p at height `zM` with probe.toScreen(camera, p) == px, by Newton's method from
 *  the plain ray's hit (so it sees through the probe's bend); none if it does not converge. */
std::optional<glm::dvec3> solveOnPlane(const ViewProbe &probe, const Camera &camera, glm::dvec2 px,
                                       glm::ivec2 viewport, double zM);

/** Following the user's position: off, north up, or course up (the camera faces the way the
 *  user moves). */
enum class FollowMode : std::uint8_t { Off, NorthUp, CourseUp };

struct FollowOptions {
    FollowMode mode = FollowMode::Off;
    /** The camera's distance at rest; it zooms out with speed, to see further ahead:
     *  distanceM * min(1 + speed / kFollowZoomSpeedMps, kFollowMaxZoom). */
    double distanceM = 400.0;
    double pitchDeg = 50.0;
    /** Where the position is drawn, as fractions of the viewport (x right, y down). */
    glm::dvec2 screenPoint{0.5, 0.7};
};
inline constexpr double kFollowZoomSpeedMps = 15.0;
inline constexpr double kFollowMaxZoom = 2.5;
/** The camera's heading, distance and pitch ease to their targets with this time constant. */
inline constexpr double kFollowEaseS = 0.6;

struct TourOptions {
    double legSeconds = 5.0;   ///< flight from one stop to the next
    double dwellSeconds = 6.0; ///< time at a stop, slowly orbiting it
    double orbitDegPerS = 4.0; ///< heading change while dwelling
};

/**
 * Gestures and camera animation for apps and the kiosk viewer. Pure: no GL, no
 * wall clock; update(dt) advances its clock, so tests and scripts are deterministic.
 *
 * Pan keeps the surface point under the finger under it (through the probe: bend, terrain,
 * roofs); zoom keeps the point under the cursor; rotate and tilt turn about the look-at.
 * A pan released while moving flings: the look-at keeps its velocity, decaying with a time
 * constant of `flingDecayS`. Any gesture stops a fling, a flight and a tour.
 */
class CameraController {
  public:
    explicit CameraController(const OrbitView &home = {}, const CameraLimits &limits = {});

    /** The probe gestures read (not owned; null: flat ground). */
    void setProbe(const ViewProbe *probe) noexcept { mProbe = probe; }
    void setViewport(int width, int height);
    glm::ivec2 viewport() const noexcept { return mViewport; }
    void setLimits(const CameraLimits &limits);
    const CameraLimits &limits() const noexcept { return mLimits; }

    const OrbitView &view() const noexcept { return mView; }
    Camera camera() const { return mView.camera(); }
    /** Jumps to `view` (clamped to the limits); stops every animation. */
    void setView(const OrbitView &view);
    const OrbitView &home() const noexcept { return mHome; }
    void setHome(const OrbitView &home) { mHome = home; }

    void panBegin(glm::dvec2 px);
    void panMove(glm::dvec2 px);
    /** Ends the pan; flings when the finger moved in the last 100 ms. */
    void panEnd();
    bool panning() const noexcept { return mPanAnchor.has_value(); }

    /** Distance / factor (factor > 1 zooms in) about the point under `px`. */
    void zoomAt(glm::dvec2 px, double factor);
    void rotate(double deltaHeadingDeg);
    void tilt(double deltaPitchDeg);

    /** Eases to `target` over `seconds` (smootherstep; a long flight rises on the way). */
    void flyTo(const OrbitView &target, double seconds);
    /** Flies from stop to stop, dwelling at each, in a loop until stopped. */
    void startTour(std::vector<OrbitView> stops, const TourOptions &options = {});
    bool touring() const noexcept { return !mTour.empty(); }
    bool flying() const noexcept { return mFlight.has_value(); }
    bool flinging() const noexcept { return glm::length(mFlingVelocity) > 0.0; }
    /** Stops fling, flight and tour, and suspends following (recenter resumes it). */
    void stop();

    /** Follows the position set with setFollowTarget (mode Off: no longer). Any gesture, flight
     *  or setView suspends following; recenter() resumes it. */
    void setFollow(const FollowOptions &options);
    const FollowOptions &followOptions() const noexcept { return mFollowOptions; }
    /** The position to follow (local metres), its heading (degrees clockwise from north; NaN:
     *  unknown, the camera keeps its own) and speed. Call it each frame before update(). */
    void setFollowTarget(glm::dvec3 positionM, double headingDeg, double speedMps);
    void recenter();
    /** Following now: a mode other than Off, a target, and no gesture since. */
    bool following() const noexcept {
        return mFollowOptions.mode != FollowMode::Off && mFollowing && mFollowTarget.has_value();
    }

    /** Advances the clock and the animations; true while the camera still moves. */
    bool update(double dtS);
    bool moving() const noexcept { return flying() || flinging() || touring() || following(); }
    double timeS() const noexcept { return mTimeS; }

    double flingDecayS = 0.35;

  private:
    struct Flight {
        OrbitView from, to;
        double startS = 0.0, seconds = 1.0;
    };
    const ViewProbe &probe() const;
    OrbitView clamped(OrbitView v) const;
    // Moves the look-at so that `anchorM` is drawn at `px` (Newton on the probe).
    void holdUnder(glm::dvec3 anchorM, glm::dvec2 px);
    void advanceTour(double dtS);

    ViewProbe mFlat;
    const ViewProbe *mProbe = nullptr;
    glm::ivec2 mViewport{1, 1};
    CameraLimits mLimits;
    OrbitView mView, mHome;
    double mTimeS = 0.0;
    std::optional<glm::dvec3> mPanAnchor;
    std::vector<std::pair<double, glm::dvec2>> mPanTrail; // recent (time, look-at)
    glm::dvec2 mFlingVelocity{0.0};
    std::optional<Flight> mFlight;
    FollowOptions mFollowOptions;
    bool mFollowing = false;
    struct FollowTarget {
        glm::dvec3 positionM{0.0};
        double headingDeg = 0.0, speedMps = 0.0;
    };
    std::optional<FollowTarget> mFollowTarget;
    void advanceFollow(double dtS);
    std::vector<OrbitView> mTour;
    TourOptions mTourOptions;
    std::size_t mTourStop = 0;
    double mDwellLeftS = 0.0;
};

} // namespace loamap

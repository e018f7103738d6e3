// SPDX-License-Identifier: MIT
// loamap-view's core, shared by the window and the headless script runner: input in
// window pixels goes to the runtime's CameraController, keys change the options, a simulated or
// real clock drives update(), and frames are drawn only when the map needs one.
#pragma once

#include "Hud.h"
#include "Trace.h"

#include <loamap/CameraController.h>
#include <loamap/MapRenderer.h>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace loamap::view {

struct ViewerOptions {
    bool hud = false;
    double idleTourS = 0.0;  ///< > 0: a landmark tour starts after this long without input
    double homeAfterS = 0.0; ///< > 0: back to the home view after this long without input
    TourOptions tour;
};

struct PickResult {
    std::uint32_t id = 0;
    std::string name;
    std::string kind;
    std::int64_t osmId = 0;
};

/** off, north-up or course-up (anything else: Off). */
FollowMode followModeOf(const std::string &name);

class Viewer {
  public:
    /** `map` draws into the framebuffer bound at render(); `home` is the view `H` returns to. */
    Viewer(std::unique_ptr<MapRenderer> map, const OrbitView &home, const ViewerOptions &options);

    void resize(int width, int height, double pixelRatio);
    int width() const noexcept { return mWidth; }
    int height() const noexcept { return mHeight; }

    // Input, window pixels (x right, y down). Every input stops a tour and restarts the idle
    // clock. The left button pans (a press and release without moving is a click: a pick); the
    // right button rotates (x) and tilts (y).
    void pointerDown(glm::dvec2 px, bool right = false);
    void pointerMove(glm::dvec2 px);
    void pointerUp(glm::dvec2 px);
    void wheel(glm::dvec2 px, double clicks); ///< > 0 zooms in
    void pinch(glm::dvec2 px, double factor); ///< > 1 zooms in
    void twist(double deltaHeadingDeg);
    void tilt(double deltaPitchDeg);
    /** A key by name: 1 2 3 L T + - V H F Esc. False for a key the viewer does not know. */
    bool key(const std::string &name);
    /** Picks at `px` and keeps the result for the HUD and the shot JSON. */
    const PickResult &click(glm::dvec2 px);

    /** Replays `fixes` as the user's position, `speed` times faster than recorded, from now. */
    void setTrace(std::vector<TraceFix> fixes, double speed);
    /** A fix now (degrees; heading NaN: unknown). */
    Result<void> setLocation(double latDeg, double lonDeg, double headingDeg, double accuracyM);
    /** The follow camera (CameraController::setFollow); Off leaves it. Following adds a lens
     *  at the user (LensAnchor::Location, kFollowLensRadiusM round, a third of that ahead) that
     *  keeps LOA0 about the position. */
    void setFollow(FollowMode mode);
    static constexpr double kFollowLensRadiusM = 150.0;

    /** Advances the viewer's clock by `dtS`: gestures' animations, kiosk timers, the map's
     *  animations, the trace. True when a frame should be drawn. */
    bool advance(double dtS);
    /** Draws one frame (and the HUD) into the bound framebuffer; records its time, up to the
     *  GPU's end of the frame when `finish` (headless: no swap to wait for). */
    FrameStats render(bool finish = false);
    /** Draws the HUD (with --hud) over the bound framebuffer. */
    void drawHud();

    bool quitRequested() const noexcept { return mQuit; }
    /** Called on `F`; the window toggles full screen. */
    std::function<void()> onFullscreen;

    MapRenderer &map() noexcept { return *mMap; }
    const CameraController &controller() const noexcept { return mController; }
    const std::optional<PickResult> &lastPick() const noexcept { return mPick; }
    std::uint64_t framesRendered() const noexcept { return mFrameMs.size(); }
    /** Wall-clock milliseconds of every render() so far. */
    const std::vector<double> &frameMs() const noexcept { return mFrameMs; }
    /** Frames per second over the last 30 rendered frames (0 before the first). */
    double fps() const;
    /** LOAs drawing at the look-at distance (contribution > 1 %). */
    std::vector<std::uint32_t> currentLoas() const;
    /** The shot's JSON: view, fps, frames, LOAs, landmarks, tour, last pick. */
    std::string stateJson() const;

  private:
    void input();
    std::vector<OrbitView> tourStops() const;
    std::string hudText() const;

    std::unique_ptr<MapRenderer> mMap;
    CameraController mController;
    ViewerOptions mOptions;
    std::unique_ptr<Hud> mHud;
    int mWidth = 1, mHeight = 1;
    double mClockS = 0.0, mIdleS = 0.0;
    bool mHomed = false, mToured = false, mQuit = false;
    // The pointer: which button, where it went down, whether it moved (a drag, not a click).
    std::optional<glm::dvec2> mDown, mLast;
    bool mRight = false, mDragged = false;
    std::optional<PickResult> mPick;
    std::vector<double> mFrameMs;
    std::optional<LensId> mDetailLens;
    std::vector<TraceFix> mTrace;
    std::size_t mTraceNext = 0;
    double mTraceStartS = 0.0, mTraceSpeed = 1.0;
};

} // namespace loamap::view

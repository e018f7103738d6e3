// SPDX-License-Identifier: MIT
// A route set on the renderer: its points and turns, the ribbon that draws it and
// the corridor and destination lenses it adds to the lens stack.
#pragma once

#include "lens/LensStack.h"
#include "route/RoutePass.h"

#include <loamap/Choremes.h>
#include <loamap/MapOptions.h>
#include <loamap/pack/Manifest.h>

#include <span>
#include <vector>

namespace loamap {

/** The route's share drawn as its choreme at a camera `distanceM` from its look-at: 0 up to
 *  LOA1's full start, 1 from twice as far, smooth between; 0 without choremes or LOA1. */
float choremeWeight(const std::vector<pack::LoaInfo> &loas, const RouteOverlayOptions &options,
                    double distanceM);

class RouteOverlay {
  public:
    /** Replaces the route (points already checked, with their maneuvers) and its lenses. */
    Result<void> set(const std::vector<glm::dvec2> &pointsM, std::span<const Maneuver> maneuvers,
                     const pack::RoadNetwork &network, const RouteOverlayOptions &options,
                     LensStack &lenses);
    void clear(LensStack &lenses);
    /** Re-makes the corridor and destination lenses for new options. */
    Result<void> refreshLenses(const RouteOverlayOptions &options, LensStack &lenses);
    /** The app removed one of the route's lenses itself. */
    void forgetLens(LensId id);

    const std::vector<glm::dvec2> &points() const noexcept { return mPoints; }
    const std::vector<glm::dvec2> &turns() const noexcept { return mTurns; }
    const RoutePass &pass() const noexcept { return mPass; }
    /** The route as a wayfinding choreme, and its ribbon. */
    const ChoremeRoute &choreme() const noexcept { return mChoreme; }
    const RoutePass &choremePass() const noexcept { return mChoremePass; }
    /** Forgets the GL objects (inside a gl::ContextLostScope); the next draws upload again. */
    void forgetGl() { mPass.forgetGl(), mChoremePass.forgetGl(); }

  private:
    std::vector<glm::dvec2> mPoints, mTurns;
    RoutePass mPass, mChoremePass;
    ChoremeRoute mChoreme;
    LensId mCorridor = 0, mDestination = 0; // 0: none
};

} // namespace loamap

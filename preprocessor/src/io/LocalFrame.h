// SPDX-License-Identifier: MIT
#pragma once

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <memory>
#include <optional>

namespace loamap::prep {

/** Geodetic (WGS84) <-> local ENU metres about an origin (GeographicLib LocalCartesian). */
class LocalFrame {
  public:
    LocalFrame(double latDeg, double lonDeg, double heightM = 0.0);
    ~LocalFrame();
    LocalFrame(LocalFrame &&) noexcept;
    /** East/north metres of a lon/lat on the ellipsoid at the origin's height. */
    glm::dvec2 toLocal(double lonDeg, double latDeg) const;
    glm::dvec3 toLocal(double lonDeg, double latDeg, double heightM) const;
    /** The local box (x0, y0, x1, y1) around the corners of the lon/lat box (west, south, east,
     *  north degrees): meridians converge, so its edges are not those of the corners' two. */
    std::array<double, 4> boxAround(const std::array<double, 4> &boxDeg) const;
    /** lon, lat, height of a local point. */
    glm::dvec3 toGeodetic(glm::dvec3 enu) const;

  private:
    struct Impl;
    std::unique_ptr<Impl> mImpl;
};

/** The lon/lat extent of some points: of those inside a box (every one without a box), and
 *  of every one (what a cut of the input takes its extent from). */
struct LonLatExtent {
    glm::dvec2 lo{1e9}, hi{-1e9}, allLo{1e9}, allHi{-1e9};
    void grow(glm::dvec2 lonLat, const std::optional<std::array<double, 4>> &boxDeg) {
        allLo = glm::min(allLo, lonLat), allHi = glm::max(allHi, lonLat);
        if (boxDeg && !(lonLat.x >= (*boxDeg)[0] && lonLat.x <= (*boxDeg)[2] &&
                        lonLat.y >= (*boxDeg)[1] && lonLat.y <= (*boxDeg)[3]))
            return;
        lo = glm::min(lo, lonLat), hi = glm::max(hi, lonLat);
    }
};

/** A `--bbox` cut in a frame: the pack's extent (the input's, `inputM`, within the box around
 *  the box's corners) and, with `contextM` > 0, the box grown by that in degrees and the
 *  extent the cells are made over (the input's within the grown box's corners), with bit i
 *  set where side i (x0, y0, x1, y1) of it stops inside the input (SourceData::cellBoundsM). */
struct CutExtents {
    std::array<double, 4> boundsM{}, cellBoundsM{};
    std::uint8_t cellBoundsCut = 0;
    std::optional<std::array<double, 4>> contextDeg;
};
CutExtents cutExtents(const LocalFrame &frame, const std::array<double, 4> &inputM,
                      const std::array<double, 4> &boxDeg, double contextM);

} // namespace loamap::prep

// SPDX-License-Identifier: MIT
#pragma once

#include <glm/glm.hpp>

namespace loamap {

/**
 * WGS84 geodetic (degrees, metres above the ellipsoid) to local ENU metres about an origin,
 * through ECEF. The runtime's own few lines (it may not link GeographicLib); a test checks
 * them against GeographicLib's LocalCartesian to 1 mm.
 */
glm::dvec3 geodeticToEnu(double originLatDeg, double originLonDeg, double originHeightM,
                         double latDeg, double lonDeg, double heightM);

/** The inverse: local ENU metres about the origin to latitude, longitude (degrees) and height
 *  (metres above the ellipsoid). */
glm::dvec3 enuToGeodetic(double originLatDeg, double originLonDeg, double originHeightM,
                         const glm::dvec3 &enuM);

} // namespace loamap

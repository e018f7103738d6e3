// SPDX-License-Identifier: MIT
#include <loamap/Geodesy.h>

#include <algorithm>
#include <cmath>

namespace loamap {

namespace {

constexpr double kA = 6378137.0;           // WGS84 semi-major axis
constexpr double kF = 1.0 / 298.257223563; // flattening
constexpr double kE2 = kF * (2.0 - kF);    // first eccentricity squared

glm::dvec3 toEcef(double latDeg, double lonDeg, double h) {
    const double lat = glm::radians(latDeg), lon = glm::radians(lonDeg);
    const double s = std::sin(lat), c = std::cos(lat);
    const double n = kA / std::sqrt(1.0 - kE2 * s * s);
    return {(n + h) * c * std::cos(lon), (n + h) * c * std::sin(lon), (n * (1.0 - kE2) + h) * s};
}

} // namespace

glm::dvec3 geodeticToEnu(double lat0, double lon0, double h0, double lat, double lon, double h) {
    const glm::dvec3 d = toEcef(lat, lon, h) - toEcef(lat0, lon0, h0);
    const double phi = glm::radians(lat0), lam = glm::radians(lon0);
    const double sp = std::sin(phi), cp = std::cos(phi), sl = std::sin(lam), cl = std::cos(lam);
    return {-sl * d.x + cl * d.y, -sp * cl * d.x - sp * sl * d.y + cp * d.z,
            cp * cl * d.x + cp * sl * d.y + sp * d.z};
}

glm::dvec3 enuToGeodetic(double lat0, double lon0, double h0, const glm::dvec3 &e) {
    const double phi = glm::radians(lat0), lam = glm::radians(lon0);
    const double sp = std::sin(phi), cp = std::cos(phi), sl = std::sin(lam), cl = std::cos(lam);
    // The transpose of geodeticToEnu's rotation.
    const glm::dvec3 p = toEcef(lat0, lon0, h0) +
                         glm::dvec3(-sl * e.x - sp * cl * e.y + cp * cl * e.z,
                                    cl * e.x - sp * sl * e.y + cp * sl * e.z, cp * e.y + sp * e.z);
    // ECEF to geodetic: the latitude iterated from the spherical guess (converges to well
    // under a millimetre in a few steps anywhere near the surface).
    const double r = std::hypot(p.x, p.y);
    double lat = std::atan2(p.z, r * (1.0 - kE2)), h = 0.0;
    for (int i = 0; i < 6; ++i) {
        const double s = std::sin(lat);
        const double n = kA / std::sqrt(1.0 - kE2 * s * s);
        h = r / std::max(std::cos(lat), 1e-12) - n;
        lat = std::atan2(p.z, r * (1.0 - kE2 * n / (n + h)));
    }
    return {glm::degrees(lat), glm::degrees(std::atan2(p.y, p.x)), h};
}

} // namespace loamap

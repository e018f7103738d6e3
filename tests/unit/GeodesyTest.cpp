// SPDX-License-Identifier: MIT
// The runtime's geodetic->ENU (used by the C API's lat/lon camera) agrees with GeographicLib's
// LocalCartesian (used by the preprocessor) to a millimetre across a city.
#include "io/LocalFrame.h"

#include <loamap/Geodesy.h>

#include <gtest/gtest.h>

TEST(GeodesyTest, RuntimeEnuMatchesGeographicLib) {
    const double lat0 = 43.7374, lon0 = 7.4242;
    const loamap::prep::LocalFrame frame(lat0, lon0, 0.0);
    for (double dlat : {-0.05, 0.0, 0.013, 0.05})
        for (double dlon : {-0.07, 0.0, 0.021, 0.07})
            for (double h : {0.0, 150.0, 2000.0}) {
                const glm::dvec3 a = frame.toLocal(lon0 + dlon, lat0 + dlat, h);
                const glm::dvec3 b =
                    loamap::geodeticToEnu(lat0, lon0, 0.0, lat0 + dlat, lon0 + dlon, h);
                EXPECT_NEAR(glm::distance(a, b), 0.0, 1e-3) << dlat << " " << dlon << " " << h;
            }
}

// enuToGeodetic inverts it (feature and POI positions in the C API), and agrees with
// GeographicLib's LocalCartesian::Reverse, at a city and far from one.
TEST(GeodesyTest, EnuToGeodeticInvertsAndMatchesGeographicLib) {
    for (const auto &[lat0, lon0] : {std::pair{43.7374, 7.4242}, {60.17, 24.94}, {-33.9, 151.2}}) {
        const loamap::prep::LocalFrame frame(lat0, lon0, 0.0);
        for (const glm::dvec3 e : {glm::dvec3(0.0), glm::dvec3(1234.5, -876.0, 35.0),
                                   glm::dvec3(-20000.0, 15000.0, 800.0)}) {
            const glm::dvec3 g = loamap::enuToGeodetic(lat0, lon0, 0.0, e);
            const glm::dvec3 back = loamap::geodeticToEnu(lat0, lon0, 0.0, g.x, g.y, g.z);
            EXPECT_NEAR(glm::distance(back, e), 0.0, 1e-4);
            const glm::dvec3 a = frame.toLocal(g.y, g.x, g.z);
            EXPECT_NEAR(glm::distance(a, e), 0.0, 1e-3) << lat0 << " " << e.x;
        }
    }
}

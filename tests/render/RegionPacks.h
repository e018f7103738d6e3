// SPDX-License-Identifier: MIT
// The sample cut into two boxes at its origin's longitude (as `loamap-pack --bbox` cuts an
// input), for the tests of several packs in one map. Real data: the sample (© OpenStreetMap
// contributors, ODbL).
#pragma once

#include "TestPacks.h"
#include "io/OsmReader.h"

#include <loamap/Geodesy.h>
#include <loamap/MapRenderer.h>

#include <gtest/gtest.h>

namespace loamap::test {

inline std::shared_ptr<const pack::PackReader> monacoIn(std::array<double, 4> bbox) {
    prep::Settings s;
    s.bboxDeg = bbox;
    auto d = prep::readOsm(std::string(LOAMAP_TEST_DATA_DIR) + "/osm/monaco-latest.osm.pbf", s);
    EXPECT_TRUE(d) << d.error().describe();
    return d ? packFrom(std::move(*d), s) : nullptr;
}

// The sample cut at its origin's longitude: the west and the east pack, made once.
struct Halves {
    std::shared_ptr<const pack::PackReader> west, east;
};
inline const Halves &halves() {
    static const Halves h = [] {
        const pack::Origin &o = monaco()->manifest().origin;
        return Halves{monacoIn({o.lonDeg - 1.0, o.latDeg - 1.0, o.lonDeg, o.latDeg + 1.0}),
                      monacoIn({o.lonDeg, o.latDeg - 1.0, o.lonDeg + 1.0, o.latDeg + 1.0})};
    }();
    return h;
}

// A point of the whole pack's frame in another pack's.
inline glm::dvec2 carried(const pack::Manifest &from, const pack::Manifest &to, glm::dvec2 p) {
    const pack::Origin &a = from.origin, &b = to.origin;
    const glm::dvec3 g = enuToGeodetic(a.latDeg, a.lonDeg, a.heightM, glm::dvec3(p, 0.0));
    return glm::dvec2(geodeticToEnu(b.latDeg, b.lonDeg, b.heightM, g.x, g.y, g.z));
}

// A camera looking at a geodetic point, in pack `m`'s frame.
inline Camera at(const pack::Manifest &m, double latDeg, double lonDeg, double distanceM) {
    const glm::dvec3 p = geodeticToEnu(m.origin.latDeg, m.origin.lonDeg, m.origin.heightM, latDeg,
                                       lonDeg, m.origin.heightM);
    return Camera::lookAt(glm::dvec3(p.x, p.y, 0.0), distanceM, 50.0, 20.0);
}

} // namespace loamap::test

// SPDX-License-Identifier: MIT
// The skyline's peaks are landmarks (landmarks/landmarks.h): the tallest tower of a district of
// towers, which the thesis' cell test averages away, on synthetic districts and on the bundled
// cities (© OpenStreetMap contributors, ODbL).
#include "geom/polygon.h"
#include "io/OsmReader.h"
#include "landmarks/landmarks.h"
#include "pipeline/pipeline.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

using namespace loamap;
using namespace loamap::prep;

namespace {

Polygon square(double x, double y, double side) {
    Polygon p;
    p.outer = {{x, y}, {x + side, y}, {x + side, y + side}, {x, y + side}};
    return p;
}

Building building(std::int64_t id, double x, double y, double h, bool measured = true) {
    Building b;
    b.osmId = id;
    b.setFootprint(square(x - 8, y - 8, 16));
    b.heightM = h;
    b.heightDefaulted = !measured;
    b.areaM2 = area(b.footprint());
    b.centroidM = centroid(b.footprint());
    return b;
}

// A district in one 300 m cell: 32 towers of 60-72 m and 8 houses of 10 m on a 40 m grid,
// the 87 m tower in the middle; 2 km east a suburb cell of 9 m houses (height defaulted) with
// a measured 12 m house and, 300 m from it, a 30 m block of flats.
struct Districts {
    SourceData data;
    std::vector<Polygon> cells{square(-150, -150, 300), square(1800, -200, 400)};
    std::vector<std::optional<std::uint32_t>> cellOf;
    std::size_t tower = 0, house = 0, flats = 0;
};

Districts districts() {
    Districts d;
    std::int64_t id = 1;
    int k = 0;
    for (int gy = -3; gy <= 3; ++gy)
        for (int gx = -3; gx <= 3; ++gx) {
            if (std::abs(gx) == 3 && std::abs(gy) == 3) continue; // 45 places, 41 used
            if (k >= 41) break;
            const bool middle = gx == 0 && gy == 0;
            const double h = middle ? 87.0 : (k % 5 < 4 ? 60.0 + double(k % 13) : 10.0);
            if (middle) d.tower = d.data.buildings.size();
            d.data.buildings.push_back(building(id++, 40.0 * gx, 40.0 * gy, h));
            d.cellOf.push_back(0u);
            ++k;
        }
    for (int gy = 0; gy < 10; ++gy)
        for (int gx = 0; gx < 10; ++gx) {
            const double x = 1850.0 + 30.0 * gx, y = -150.0 + 30.0 * gy;
            double h = 9.0;
            bool measured = false;
            if (gx == 1 && gy == 1) h = 12.0, measured = true, d.house = d.data.buildings.size();
            if (gx == 9 && gy == 9) h = 30.0, measured = true, d.flats = d.data.buildings.size();
            d.data.buildings.push_back(building(id++, x, y, h, measured));
            d.cellOf.push_back(1u);
        }
    d.data.boundsM = {-200, -250, 2250, 250};
    return d;
}

} // namespace

// The cell test misses the 87 m tower (its cell mixes towers and houses: a wide spread); the
// skyline test finds it, and the 30 m flats among houses, and nothing else.
TEST(SkylineTest, TheTallestTowerOfADistrictOfTowersIsALandmark) {
    const Districts d = districts();
    double sumHA = 0, sumA = 0, sumH2A = 0;
    for (std::size_t i = 0; i < d.data.buildings.size(); ++i)
        if (*d.cellOf[i] == 0) {
            const Building &b = d.data.buildings[i];
            sumHA += b.heightM * b.areaM2, sumA += b.areaM2,
                sumH2A += b.heightM * b.heightM * b.areaM2;
        }
    const double mean = sumHA / sumA, sigma = std::sqrt(sumH2A / sumA - mean * mean);
    ASSERT_LT(d.data.buildings[d.tower].heightM - mean, Settings{}.landmarkK * sigma)
        << "the district must defeat the cell test";

    const double radius = prominenceRadiusM(d.data, d.cells, d.cellOf);
    EXPECT_NEAR(radius, kProminenceCells * 400.0, 1e-6); // most buildings: the 400 m cell
    const std::vector<bool> peaks = skylinePeaks(d.data.buildings, 200.0);
    std::set<std::size_t> found;
    for (std::size_t i = 0; i < peaks.size(); ++i)
        if (peaks[i]) found.insert(i);
    EXPECT_EQ(found, (std::set<std::size_t>{d.tower, d.flats}));

    const auto lms = detectLandmarks(d.data, d.cells, d.cellOf, Settings{});
    std::set<std::size_t> landmarks;
    for (const LandmarkInfo &l : lms)
        landmarks.insert(l.building);
    EXPECT_TRUE(landmarks.count(d.tower));
    EXPECT_TRUE(landmarks.count(d.flats));
    EXPECT_FALSE(landmarks.count(d.house)); // 12 m: under twice the city's median height
}

// A tower only a little above the next (80 m by 72 m: 1.11) is no peak; two equal towers are
// neither; a building without a height of its own never is, nor a house among houses.
TEST(SkylineTest, APeakStandsClearOfTheNextAndHasAHeightOfItsOwn) {
    std::vector<Building> b = {building(1, 0, 0, 80),    building(2, 100, 0, 72),
                               building(3, 0, 100, 10),  building(4, 2000, 0, 50),
                               building(5, 2100, 0, 50), building(6, 4000, 0, 60, false),
                               building(7, 4100, 0, 10)};
    for (int i = 0; i < 8; ++i) // a suburb: the city's median height is 10 m
        b.push_back(building(100 + i, 6000 + 30 * i, 0, 10));
    const std::vector<bool> peaks = skylinePeaks(b, 300.0);
    for (std::size_t i = 0; i < b.size(); ++i)
        EXPECT_FALSE(peaks[i]) << "building " << b[i].osmId;
    b[0].heightM = 90.0; // 1.25 over the next
    EXPECT_TRUE(skylinePeaks(b, 300.0)[0]);
    EXPECT_FALSE(skylinePeaks(b, 0.0)[0]); // no radius: no peaks
}

// On every bundled city, each district's tallest measured building (a skyline peak) is a
// landmark of the pack, and so is the city's tallest.
TEST(SkylineTest, OnTheBundledCitiesEveryPeakIsALandmark) {
    for (const char *file : {"monaco-latest.osm.pbf", "Helsinki.osm.pbf"}) {
        auto d = readOsm(std::string(LOAMAP_TEST_DATA_DIR) + "/osm/" + file, Settings{});
        ASSERT_TRUE(d) << file;
        auto built = buildPackFromData(*d, Settings{}, {});
        ASSERT_TRUE(built) << built.error().describe();
        std::set<std::int64_t> landmarks;
        for (const auto &l : built->manifest.landmarks)
            landmarks.insert(l.osmId);
        // The radius the pack used: from its LOA1 cells, which the test does not have; any
        // radius up to a kilometre must give peaks the pack has (a smaller radius, more peaks).
        const std::vector<bool> peaks = skylinePeaks(d->buildings, 100.0);
        std::size_t tallest = d->buildings.size(), count = 0;
        for (std::size_t i = 0; i < d->buildings.size(); ++i) {
            const Building &b = d->buildings[i];
            if (!b.heightDefaulted &&
                (tallest == d->buildings.size() || b.heightM > d->buildings[tallest].heightM))
                tallest = i;
        }
        ASSERT_LT(tallest, d->buildings.size()) << file;
        EXPECT_TRUE(landmarks.count(d->buildings[tallest].osmId))
            << file << ": the tallest building, " << d->buildings[tallest].heightM << " m";
        const std::vector<bool> wide = skylinePeaks(d->buildings, 1000.0);
        for (std::size_t i = 0; i < d->buildings.size(); ++i) {
            count += peaks[i];
            if (wide[i]) {
                EXPECT_TRUE(landmarks.count(d->buildings[i].osmId))
                    << file << ": the peak " << d->buildings[i].osmId << " ("
                    << d->buildings[i].heightM << " m)";
            }
        }
        EXPECT_GT(count, 0u) << file;
    }
}

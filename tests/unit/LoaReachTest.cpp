// SPDX-License-Identifier: MIT
// The LOAs a pack stores are those a user can see: each grows over the finer one and takes over
// within the distance a camera goes (generalize/loascale.h).
#include "generalize/loascale.h"
#include "io/OsmReader.h"
#include "pipeline/pipeline.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

using namespace loamap;
using namespace loamap::prep;

// Only the LOAs a user can see are stored: each next one while its typical element grows by a
// quarter and it takes over within the reach (4 extents, a fifth to spare).
TEST(LoaReachTest, OnlyLoasThatGrowAndAreReachedAreKept) {
    LoaScale scale;
    scale.edgesM = {0, 500, 5000, 50000, 60000};
    scale.typicalSizeM = {10, 100, 1000, 1050, 5000};
    const std::array<double, 4> box{0, 0, 10000, 6000}; // reach 40 km
    EXPECT_EQ(reachableLoaCount(scale, box), 3u);       // LOA3 barely grows
    scale.typicalSizeM[3] = 2000;
    EXPECT_EQ(reachableLoaCount(scale, box), 3u); // LOA3 grows but takes over at 50 km
    EXPECT_EQ(reachableLoaCount(scale, {0, 0, 20000, 100}), 5u); // reach 80 km: all
    scale.typicalSizeM.assign(5, 0.0);                           // the fixed table
    EXPECT_EQ(reachableLoaCount(scale, box), 5u);
}

// Every stored LOA of the bundled cities is fully shown at a distance a camera reaches
// (© OpenStreetMap contributors, ODbL).
TEST(LoaReachTest, EveryStoredLoaOfTheBundledCitiesIsShownWithinTheCamerasReach) {
    for (const char *file : {"monaco-latest.osm.pbf", "Helsinki.osm.pbf", "monaco.osm.pbf"}) {
        auto d = readOsm(std::string(LOAMAP_TEST_DATA_DIR) + "/osm/" + file, Settings{});
        ASSERT_TRUE(d) << file;
        auto built = buildPackFromData(*d, Settings{}, {});
        ASSERT_TRUE(built) << built.error().describe();
        const pack::Manifest &m = built->manifest;
        const auto &b = m.origin.boundsM;
        const double reach = kReachExtents * std::max(b[2] - b[0], b[3] - b[1]);
        ASSERT_GE(m.loas.size(), 2u) << file;
        for (std::size_t k = 0; k < m.loas.size(); ++k) {
            EXPECT_LE(m.loas[k].rangeM[1] * 1.2, reach) << file << " LOA" << k;
            if (k + 1 < m.loas.size()) { // dominant somewhere: fully shown before it hands over
                EXPECT_LT(m.loas[k].rangeM[1], m.loas[k].rangeM[2]) << file << " LOA" << k;
            }
        }
    }
}

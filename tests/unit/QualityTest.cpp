// SPDX-License-Identifier: MIT
// The pack's quality per LOA (loamap/pack/Quality.h): the Hausdorff distance on known shapes,
// and on the bundled sample (© OpenStreetMap contributors, ODbL) the volume error the packer
// reports and positional errors that grow with the LOA.
#include "io/OsmReader.h"
#include "pipeline/pipeline.h"

#include <loamap/pack/PackReader.h>
#include <loamap/pack/PackWriter.h>
#include <loamap/pack/Quality.h>

#include <gtest/gtest.h>

using namespace loamap;
namespace lq = loamap::pack;
using lq::Triangle2;

namespace {

std::vector<Triangle2> rect(float x0, float y0, float x1, float y1) {
    return {Triangle2{glm::vec2(x0, y0), glm::vec2(x1, y0), glm::vec2(x1, y1)},
            Triangle2{glm::vec2(x0, y0), glm::vec2(x1, y1), glm::vec2(x0, y1)}};
}

} // namespace

// A block of 100 x 100 m over a building that fills its west half: the block's east edge is
// 50 m from the building (the building lies inside the block: 0 the other way); over two 10 m
// squares in opposite corners, its other two corners are 90 m from either. Within a cell.
TEST(QualityTest, HausdorffOfKnownShapes) {
    const auto block = rect(0, 0, 100, 100);
    EXPECT_NEAR(lq::hausdorffM(block, rect(0, 0, 50, 100)), 50.0, 0.5);
    EXPECT_NEAR(lq::hausdorffM(rect(0, 0, 50, 100), block), 50.0, 0.5);
    EXPECT_NEAR(lq::hausdorffM(block, block), 0.0, 0.5);
    auto corners = rect(0, 0, 10, 10);
    const auto far = rect(90, 90, 100, 100);
    corners.insert(corners.end(), far.begin(), far.end());
    EXPECT_NEAR(lq::hausdorffM(block, corners), 90.0, 0.6);
    EXPECT_EQ(lq::hausdorffM(block, {}), 0.0);
}

TEST(QualityTest, TheSamplesBlocksAgainstTheirBuildings) {
    auto data = prep::readOsm(std::string(LOAMAP_TEST_DATA_DIR) + "/osm/monaco-latest.osm.pbf", {});
    ASSERT_TRUE(data);
    auto built = prep::buildPackFromData(*data, {}, {});
    ASSERT_TRUE(built) << built.error().describe();
    auto bytes = pack::serializePack(built->manifest, built->blobs);
    ASSERT_TRUE(bytes);
    auto reader = pack::PackReader::fromBytes(*bytes);
    ASSERT_TRUE(reader);
    auto q = lq::measureQuality(*reader);
    ASSERT_TRUE(q) << q.error().message;
    ASSERT_EQ(q->size(), built->manifest.loas.size() - 1);
    for (std::size_t k = 0; k < q->size(); ++k) {
        SCOPED_TRACE("LOA" + std::to_string(k + 1));
        const lq::LoaQuality &l = (*q)[k];
        EXPECT_GT(l.blocks, 0u);
        // The volume error of the blocks as stored is the packer's, with the sparse-cell rule.
        EXPECT_NEAR(l.volumeError, built->report.volumeErrorAfter[k],
                    0.02 * built->report.volumeErrorAfter[k] + 0.01);
        EXPECT_GT(l.hausdorffMeanM, 0.0);
        EXPECT_GE(l.hausdorffP95M, l.hausdorffMeanM * 0.5);
        if (k > 0) {
            EXPECT_GE(l.hausdorffMeanM, (*q)[k - 1].hausdorffMeanM) << "coarser is farther";
        }
    }
}

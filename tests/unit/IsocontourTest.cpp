// SPDX-License-Identifier: MIT
// The CPU step tessellation (the reference): watertight, consistently oriented, treads on
// isovalues, tread area = input area; on a real DEM tile and adversarial synthetic ones.
#include <loamap/Isocontours.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <random>
#include <tuple>

using namespace loamap;

namespace {

struct Grid {
    std::vector<glm::vec3> positions;
    std::vector<std::uint32_t> indices;
    float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

// n x n nodes, `spacing` apart, heights from f(i, j); alternating diagonals.
template <typename F> Grid makeGrid(int n, float spacing, F &&f) {
    Grid g;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
            g.positions.emplace_back(i * spacing, j * spacing, f(i, j));
    for (int j = 0; j + 1 < n; ++j)
        for (int i = 0; i + 1 < n; ++i) {
            const std::uint32_t a = j * n + i, b = a + 1, c = a + n, d = c + 1;
            if ((i + j) % 2)
                g.indices.insert(g.indices.end(), {a, b, d, a, d, c});
            else
                g.indices.insert(g.indices.end(), {a, b, c, b, d, c});
        }
    g.x1 = g.y1 = (n - 1) * spacing;
    return g;
}

double inputArea(const Grid &g) {
    double a = 0;
    for (std::size_t t = 0; t < g.indices.size(); t += 3) {
        const glm::dvec3 p(g.positions[g.indices[t]]), q(g.positions[g.indices[t + 1]]),
            r(g.positions[g.indices[t + 2]]);
        a += 0.5 * std::abs((q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x));
    }
    return a;
}

using Key = std::tuple<float, float, float>;

void checkStepped(const Grid &g, const Isovalues &iso, const char *what) {
    SCOPED_TRACE(what);
    const SteppedMesh m = tessellateSteps(g.positions, g.indices, iso, 2);
    ASSERT_GT(m.treadTriangles, 0u);
    // 1. Treads lie on isovalues; their projected area equals the input's.
    double treadArea = 0;
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
        const StepVertex &a = m.vertices[m.indices[t]];
        const StepVertex &b = m.vertices[m.indices[t + 1]];
        const StepVertex &c = m.vertices[m.indices[t + 2]];
        if (a.normal.z < 0.5f) continue; // wall
        ASSERT_EQ(a.quantizedM, b.quantizedM);
        ASSERT_EQ(a.quantizedM, c.quantizedM);
        const double k = (double(a.quantizedM) - iso.baseM) / iso.stepM;
        ASSERT_NEAR(k, std::round(k), 1e-4) << "tread not on an isovalue";
        const double area = 0.5 * ((double(b.positionEnu.x) - a.positionEnu.x) *
                                       (double(c.positionEnu.y) - a.positionEnu.y) -
                                   (double(b.positionEnu.y) - a.positionEnu.y) *
                                       (double(c.positionEnu.x) - a.positionEnu.x));
        ASSERT_GT(area, 0.0) << "tread not counter-clockwise from above";
        treadArea += area;
    }
    const double want = inputArea(g);
    EXPECT_NEAR(treadArea, want, 1e-6 * want);
    // 2. Watertight and consistently oriented: on the stepped surface (x, y, z_q) every edge
    //    off the grid's border is used exactly twice, once in each direction.
    std::map<std::pair<Key, Key>, int> directed;
    for (std::size_t t = 0; t < m.indices.size(); t += 3)
        for (int e = 0; e < 3; ++e) {
            const StepVertex &a = m.vertices[m.indices[t + e]];
            const StepVertex &b = m.vertices[m.indices[t + (e + 1) % 3]];
            directed[{Key{a.positionEnu.x, a.positionEnu.y, a.quantizedM},
                      Key{b.positionEnu.x, b.positionEnu.y, b.quantizedM}}]++;
        }
    auto onBorder = [&](const Key &k) {
        const float x = std::get<0>(k), y = std::get<1>(k);
        return x == g.x0 || x == g.x1 || y == g.y0 || y == g.y1;
    };
    std::size_t interior = 0;
    for (const auto &[edge, count] : directed) {
        const bool border = onBorder(edge.first) && onBorder(edge.second) &&
                            (std::get<0>(edge.first) == std::get<0>(edge.second) ||
                             std::get<1>(edge.first) == std::get<1>(edge.second));
        if (border) continue;
        ++interior;
        ASSERT_EQ(count, 1) << "edge used twice in one direction (orientation)";
        auto back = directed.find({edge.second, edge.first});
        ASSERT_TRUE(back != directed.end())
            << "open edge (hole) at " << std::get<0>(edge.first) << "," << std::get<1>(edge.first);
        ASSERT_EQ(back->second, 1);
    }
    EXPECT_GT(interior, 0u);
}

std::vector<float> readHgtWindow(const std::string &path, int x0, int y0, int n) {
    // SRTM3 .hgt: 1201 x 1201 big-endian int16, row 0 north.
    std::ifstream in(path, std::ios::binary);
    std::vector<unsigned char> raw((std::istreambuf_iterator<char>(in)), {});
    std::vector<float> out;
    if (raw.size() != 1201u * 1201u * 2u) return out;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const std::size_t k = (std::size_t(y0 + (n - 1 - j)) * 1201 + (x0 + i)) * 2;
            const auto v = std::int16_t(std::uint16_t(raw[k] << 8 | raw[k + 1]));
            out.push_back(v == -32768 ? 0.0f : float(v));
        }
    return out;
}

} // namespace

TEST(IsocontourTest, RealDemTileAtSeveralLevelCounts) {
    // Montserrat, Catalonia (SRTM3 N41E001): 64 x 64 samples at ~90 m.
    const int n = 64;
    const auto h =
        readHgtWindow(std::string(LOAMAP_TEST_DATA_DIR) + "/dem/N41E001.hgt", 780, 420, n);
    ASSERT_EQ(h.size(), std::size_t(n) * n);
    const Grid g = makeGrid(n, 90.0f, [&](int i, int j) { return h[std::size_t(j) * n + i]; });
    const auto [lo, hi] = std::minmax_element(h.begin(), h.end());
    EXPECT_GT(*hi - *lo, 300.0f); // hilly
    for (int levels : {5, 10, 20, 50, 120}) {
        char label[32];
        std::snprintf(label, sizeof label, "%d levels", levels);
        checkStepped(g, isovaluesForLevels(*lo, *hi, levels), label);
    }
}

TEST(IsocontourTest, AdversarialSyntheticTiles) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    // Spikes: random needles over a flat plain.
    checkStepped(
        makeGrid(33, 10.0f, [&](int, int) { return u(rng) < 0.1f ? 500.0f * u(rng) : 3.0f; }),
        {0.0, 7.0}, "spikes");
    // 100+ levels on a steep ramp.
    checkStepped(
        makeGrid(17, 25.0f, [](int i, int j) { return 40.0f * float(i) + 3.0f * float(j); }),
        {0.0, 1.5}, "150 levels");
    // Plateaus exactly on isovalues, and vertices exactly on them everywhere.
    checkStepped(
        makeGrid(25, 8.0f, [](int i, int j) { return 10.0f * float(((i / 4) + (j / 5)) % 4); }),
        {0.0, 10.0}, "plateaus on isovalues");
    checkStepped(makeGrid(25, 8.0f, [&](int, int) { return 5.0f * std::floor(u(rng) * 6.0f); }),
                 {0.0, 5.0}, "every vertex on an isovalue");
    // Negative heights below the base, fractional base.
    checkStepped(
        makeGrid(20, 12.0f,
                 [&](int i, int j) { return -30.0f + 4.0f * float(i) - 2.0f * float(j) + u(rng); }),
        {2.5, 3.3}, "below the base");
}

TEST(IsocontourTest, DegenerateTrianglesAddNothingAndBreakNothing) {
    Grid g = makeGrid(9, 10.0f, [](int i, int j) { return float(i * j); });
    const std::size_t before = g.indices.size();
    // Zero-area triangles: a repeated vertex and three collinear vertices.
    g.indices.insert(g.indices.end(), {0, 0, 1, 0, 1, 2, 10, 20, 30});
    const SteppedMesh a =
        tessellateSteps(g.positions, std::span(g.indices).first(before), {0.0, 4.0}, 1);
    const SteppedMesh b = tessellateSteps(g.positions, g.indices, {0.0, 4.0}, 1);
    EXPECT_EQ(a.indices.size(), b.indices.size());
    // Out-of-range indices are skipped, not read.
    std::vector<std::uint32_t> bad = {0, 1, 99999};
    EXPECT_TRUE(tessellateSteps(g.positions, bad, {0.0, 4.0}, 1).indices.empty());
}

TEST(IsocontourTest, OutputDoesNotDependOnThreadCount) {
    const Grid g = makeGrid(
        80, 5.0f, [](int i, int j) { return 50.0f * std::sin(i * 0.1f) * std::cos(j * 0.13f); });
    const SteppedMesh one = tessellateSteps(g.positions, g.indices, {0.0, 3.0}, 1);
    const SteppedMesh two = tessellateSteps(g.positions, g.indices, {0.0, 3.0}, 2);
    ASSERT_EQ(one.vertices.size(), two.vertices.size());
    EXPECT_EQ(one.indices, two.indices);
    EXPECT_EQ(std::memcmp(one.vertices.data(), two.vertices.data(),
                          one.vertices.size() * sizeof(StepVertex)),
              0);
}

TEST(IsocontourTest, QuantizeIsTheGreatestIsovalueBelow) {
    const Isovalues iso{2.0, 5.0};
    EXPECT_EQ(iso.quantize(2.0), 2.0);
    EXPECT_EQ(iso.quantize(6.99), 2.0);
    EXPECT_EQ(iso.quantize(7.0), 7.0);
    EXPECT_EQ(iso.quantize(-0.5), -3.0);
    const Isovalues levels = isovaluesForLevels(100.0, 600.0, 10);
    EXPECT_DOUBLE_EQ(levels.stepM, 50.0);
}

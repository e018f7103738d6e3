// SPDX-License-Identifier: MIT
#include "ArchipelagoBench.h"

#include "pipeline/pipeline.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>

namespace loamap::bench {

using namespace prep;

void shiftPolygon(Polygon &polygon, glm::dvec2 offset) {
    for (auto &p : polygon.outer)
        p += offset;
    for (auto &h : polygon.holes)
        for (auto &p : h)
            p += offset;
}

SourceData archipelago(const SourceData &city, int islands, double extentKm) {
    const auto &b = city.boundsM;
    const double side = std::sqrt((b[2] - b[0]) * (b[3] - b[1]) / std::max(islands, 1));
    const int nx = std::max(1, int(std::ceil((b[2] - b[0]) / side)));
    auto cellOf = [&](glm::dvec2 p) {
        const int i = std::clamp(int((p.x - b[0]) / side), 0, nx - 1);
        const int j = std::max(0, int((p.y - b[1]) / side));
        return j * nx + i;
    };
    // Each cell's place: a deterministic scatter (a linear congruential sequence) over the area.
    std::map<int, glm::dvec2> offsets;
    std::uint64_t seed = 12345;
    auto next = [&] {
        seed = seed * 6364136223846793005ull + 1442695040888963407ull;
        return double(seed >> 11) / double(1ull << 53);
    };
    const double w = extentKm * 1000.0, h = w / 3.0;
    auto offsetOf = [&](int cell) {
        auto it = offsets.find(cell);
        if (it != offsets.end()) return it->second;
        const glm::dvec2 centre(b[0] + ((cell % nx) + 0.5) * side,
                                b[1] + ((cell / nx) + 0.5) * side);
        const glm::dvec2 at(b[0] + next() * w, b[1] + next() * h);
        return offsets[cell] = at - centre;
    };
    SourceData out = city;
    out.buildings.clear(), out.roads.clear(), out.areas.clear(), out.places.clear(),
        out.pois.clear();
    std::map<int, std::array<double, 4>> boxes;
    auto grow = [&](int cell, glm::dvec2 p) {
        auto &x = boxes.try_emplace(cell, std::array<double, 4>{1e300, 1e300, -1e300, -1e300})
                      .first->second;
        x = {std::min(x[0], p.x), std::min(x[1], p.y), std::max(x[2], p.x), std::max(x[3], p.y)};
    };
    for (Building bd : city.buildings) {
        const int cell = cellOf(bd.centroidM);
        const glm::dvec2 off = offsetOf(cell);
        Polygon footprint = bd.footprint();
        shiftPolygon(footprint, off);
        for (const auto &p : footprint.outer)
            grow(cell, p);
        bd.setFootprint(std::move(footprint));
        bd.centroidM += off;
        out.buildings.push_back(std::move(bd));
    }
    for (Road r : city.roads) {
        if (r.line.empty()) continue;
        const int cell = cellOf(r.line.front());
        if (!boxes.count(cell)) continue; // a piece without buildings stays under the sea
        const glm::dvec2 off = offsetOf(cell);
        for (auto &p : r.line)
            p += off, grow(cell, p);
        out.roads.push_back(std::move(r));
    }
    for (Area a : city.areas) {
        if (a.polygon.outer.empty()) continue;
        const int cell = cellOf(a.polygon.outer.front());
        if (!boxes.count(cell)) continue;
        shiftPolygon(a.polygon, offsetOf(cell));
        out.areas.push_back(std::move(a));
    }
    out.boundsM = {1e300, 1e300, -1e300, -1e300};
    for (const auto &[cell, x] : boxes) {
        constexpr double kShoreM = 150.0;
        Road ring;
        ring.weight = kMaxWeight, ring.styleClass = 8; // a coastline
        ring.line = {{x[0] - kShoreM, x[1] - kShoreM},
                     {x[2] + kShoreM, x[1] - kShoreM},
                     {x[2] + kShoreM, x[3] + kShoreM},
                     {x[0] - kShoreM, x[3] + kShoreM},
                     {x[0] - kShoreM, x[1] - kShoreM}};
        out.roads.push_back(ring);
        out.boundsM = {std::min(out.boundsM[0], x[0] - 2 * kShoreM),
                       std::min(out.boundsM[1], x[1] - 2 * kShoreM),
                       std::max(out.boundsM[2], x[2] + 2 * kShoreM),
                       std::max(out.boundsM[3], x[3] + 2 * kShoreM)};
    }
    return out;
}

namespace {

std::size_t islandCount(const SourceData &a) {
    std::size_t n = 0;
    for (const Road &r : a.roads)
        n += r.styleClass == 8 && r.line.size() == 5;
    return n;
}

} // namespace

int runArchipelagoBench(const SourceData &city, int islands) {
    auto seconds = [](const auto &f) {
        const auto t0 = std::chrono::steady_clock::now();
        f();
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    };
    Result<BuiltPack> built = tl::unexpected(Error{});
    const double dense = seconds([&] { built = buildPackFromData(city, Settings{}, {}); });
    if (!built) return 1;
    const double perDense = 1000.0 * dense / double(city.buildings.size());
    std::printf("{\"extent_km\": \"city\", \"buildings\": %zu, \"pack_s\": %.3f, "
                "\"ms_per_building\": %.4f}\n",
                city.buildings.size(), dense, perDense);
    for (const double km : {30.0, 100.0, 300.0, 1000.0}) {
        const SourceData a = archipelago(city, islands, km);
        // The islands' share of the area: near 1 they touch and their shores cross (one
        // landmass with a tangle of coastlines, a harder case than islands far apart).
        double land = 0.0;
        for (const Road &r : a.roads)
            if (r.styleClass == 8 && r.line.size() == 5)
                land += (r.line[1].x - r.line[0].x) * (r.line[2].y - r.line[1].y);
        const double share = land / (km * 1000.0 * km * 1000.0 / 3.0);
        const double t = seconds([&] { built = buildPackFromData(a, Settings{}, {}); });
        if (!built) return 1;
        const double per = 1000.0 * t / double(a.buildings.size());
        std::printf("{\"extent_km\": %.0f, \"islands\": %zu, \"land_share\": %.3f, "
                    "\"buildings\": %zu, \"pack_s\": %.3f, \"ms_per_building\": %.4f, "
                    "\"ratio_to_city\": %.2f, \"stages_s\": {",
                    km, islandCount(a), share, a.buildings.size(), t, per, per / perDense);
        for (std::size_t i = 0; i < built->report.stages.size(); ++i)
            std::printf("%s\"%s\": %.3f", i ? ", " : "", built->report.stages[i].name.c_str(),
                        built->report.stages[i].seconds);
        std::printf("}}\n");
    }
    return 0;
}

} // namespace loamap::bench

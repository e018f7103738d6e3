// SPDX-License-Identifier: MIT
// loamap-bench --cell-windows K INPUT.osm.pbf [--cell-window-vertices N] [--threads T]:
// what computing the cells in windows costs and saves on a road network K^2 times
// the city's. Never asserts.
#include "CellWindowBench.h"

#include "cells/windows.h"
#include "features/sea.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <sys/resource.h>
#include <unistd.h>

namespace loamap::bench {

namespace {

double residentMiB() {
    std::ifstream statm("/proc/self/statm");
    double size = 0.0, resident = 0.0;
    statm >> size >> resident;
    return resident * double(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

void shift(prep::Polygon &p, glm::dvec2 by) {
    for (auto &v : p.outer)
        v += by;
    for (auto &h : p.holes)
        for (auto &v : h)
            v += by;
}

} // namespace

int runCellWindowBench(const prep::SourceData &city, int copies, std::uint32_t windowVertices,
                       int threads) {
    using namespace prep;
    // The sea as the pipeline makes it (an area, cut out of the cells), then the copies.
    SourceData withSea = city;
    for (Polygon &p : seaFromCoastline(city))
        withSea.areas.push_back({0, std::move(p), AreaClass::Water, ""});
    SourceData tiled;
    const auto &b = city.boundsM;
    const glm::dvec2 stride(b[2] - b[0], b[3] - b[1]);
    double vertices = 0.0;
    for (int j = 0; j < copies; ++j)
        for (int i = 0; i < copies; ++i) {
            const glm::dvec2 by(stride.x * i, stride.y * j);
            for (Road r : withSea.roads) {
                for (auto &v : r.line)
                    v += by;
                if (r.weight >= 1) vertices += double(r.line.size());
                tiled.roads.push_back(std::move(r));
            }
            // Each copy inside a ring road: without it the strips between the copies, which
            // no road crosses, would make one face across the whole network.
            Road ring;
            ring.weight = 1, ring.styleClass = 1;
            ring.line = {{b[0], b[1]}, {b[2], b[1]}, {b[2], b[3]}, {b[0], b[3]}, {b[0], b[1]}};
            for (auto &v : ring.line)
                v += by;
            vertices += double(ring.line.size());
            tiled.roads.push_back(std::move(ring));
            for (Area a : withSea.areas) {
                shift(a.polygon, by);
                vertices += double(a.polygon.outer.size());
                tiled.areas.push_back(std::move(a));
            }
        }
    tiled.boundsM = {b[0], b[1], b[0] + stride.x * copies, b[1] + stride.y * copies};
    Settings s;
    s.cellWindowVertices = windowVertices;
    s.threads = threads;
    const double before = residentMiB();
    WindowStats stats;
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<Polygon> cells = windowedCells(tiled, 1, s, &stats);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    struct rusage ru {};
    getrusage(RUSAGE_SELF, &ru);
    std::string perLevel;
    for (std::size_t r = 0; r < stats.computedPerRound.size(); ++r)
        perLevel += (r ? ", " : "") + std::to_string(stats.computedPerRound[r]);
    std::printf("{\"copies\": %d, \"extent_km\": [%.1f, %.1f], \"linework_vertices\": %.0f, "
                "\"cell_window_vertices\": %u, \"threads\": %d,\n \"finest_level\": %d, "
                "\"windows_per_round\": [%s], \"cells\": %zu, \"seconds\": %.2f, "
                "\"rss_before_mib\": %.0f, \"peak_rss_mib\": %.0f}\n",
                copies, stride.x * copies / 1000.0, stride.y * copies / 1000.0, vertices,
                windowVertices, threads, cellWindowLevel(tiled, 1, s), perLevel.c_str(),
                cells.size(), seconds, before, double(ru.ru_maxrss) / 1024.0);
    return 0;
}

} // namespace loamap::bench

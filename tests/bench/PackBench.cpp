// SPDX-License-Identifier: MIT
// loamap-bench --pack-only INPUT.osm.pbf [--benchmark_* flags]: times each preprocessor stage
// on a real OSM file with Google Benchmark and reports buildings per second;
// --sparse-copies N compares pack time per building with N copies spread over hundreds of km.
// Never asserts.
#include "ArchipelagoBench.h"
#include "CellWindowBench.h"
#include "FrameBench.h"
#include "IsoTableBench.h"
#include "LabelBench.h"
#include "cells/cells.h"
#include "common/RouteArgs.h"
#include "common/ViewArgs.h"
#include "generalize/generalize.h"
#include "io/OsmReader.h"
#include "pipeline/pipeline.h"

#include <loamap/Args.h>
#include <loamap/pack/PackWriter.h>

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <memory>
#include <string>
#include <sys/resource.h>
#include <vector>

using namespace loamap;
using namespace loamap::prep;

namespace {

struct Input {
    std::string path;
    SourceData data;
    Generalization generalization;
    Scene scene;
};
Input *gInput = nullptr;

void setBuildings(benchmark::State &state) {
    state.counters["buildings_per_s"] = benchmark::Counter(
        double(gInput->data.buildings.size()), benchmark::Counter::kIsIterationInvariantRate);
    state.counters["buildings"] = double(gInput->data.buildings.size());
}

void BM_ReadOsm(benchmark::State &state) {
    for (auto _ : state)
        benchmark::DoNotOptimize(readOsm(gInput->path, Settings{}));
    setBuildings(state);
}

void BM_CellsLoa1(benchmark::State &state) {
    for (auto _ : state)
        benchmark::DoNotOptimize(computeCells(gInput->data, 1, Settings{}));
    setBuildings(state);
}

void BM_Generalize(benchmark::State &state) {
    for (auto _ : state)
        benchmark::DoNotOptimize(generalize(gInput->data, Settings{}));
    setBuildings(state);
}

void BM_Geometry(benchmark::State &state) {
    for (auto _ : state)
        benchmark::DoNotOptimize(buildScene(gInput->data, gInput->generalization, Settings{}));
    setBuildings(state);
}

void BM_Tiles(benchmark::State &state) {
    for (auto _ : state) {
        TileSet tiles;
        std::vector<const ItemMesh *> items;
        for (const ItemMesh &m : gInput->scene.items)
            items.push_back(&m);
        // One span for all: the codec and quadtree cost (the pack groups by span first).
        (void)tileSpan(items, 0, 0, gInput->data.boundsM, Settings{}, tiles);
        benchmark::DoNotOptimize(tiles.blobs.data());
    }
    setBuildings(state);
}

void BM_WholePack(benchmark::State &state) {
    for (auto _ : state)
        benchmark::DoNotOptimize(buildPackFromData(gInput->data, Settings{}, {}));
    setBuildings(state);
}

// A sparse extent built from real data: `copies` copies of the city, 50..200 km apart along a
// line (deterministic spacing), each inside a coastline ring 2 km outside its extent. The
// cost of packing should follow the buildings, not the empty sea between them.
// `coast` false leaves the sea open (hard-clipped coastlines: one cell spans the extent).
SourceData sparseCopies(const SourceData &city, int copies, bool coast) {
    SourceData out = city;
    out.buildings.clear(), out.roads.clear(), out.areas.clear();
    const auto &b = city.boundsM;
    double x = 0.0;
    for (int k = 0; k < copies; ++k) {
        const glm::dvec2 off(x, 0.3 * x);
        for (Building bd : city.buildings) {
            Polygon footprint = bd.footprint();
            bench::shiftPolygon(footprint, off);
            bd.setFootprint(std::move(footprint));
            bd.centroidM += off;
            bd.osmId += std::int64_t(k) << 40;
            out.buildings.push_back(std::move(bd));
        }
        for (Road r : city.roads) {
            for (auto &p : r.line)
                p += off;
            out.roads.push_back(std::move(r));
        }
        for (Area a : city.areas) {
            bench::shiftPolygon(a.polygon, off);
            out.areas.push_back(std::move(a));
        }
        Road ring;
        ring.weight = kMaxWeight, ring.styleClass = 8;
        const double m = 2000.0;
        ring.line = {{b[0] - m, b[1] - m},
                     {b[2] + m, b[1] - m},
                     {b[2] + m, b[3] + m},
                     {b[0] - m, b[3] + m},
                     {b[0] - m, b[1] - m}};
        for (auto &p : ring.line)
            p += off;
        if (coast) out.roads.push_back(ring);
        out.boundsM[2] = std::max(out.boundsM[2], b[2] + off.x + m);
        out.boundsM[3] = std::max(out.boundsM[3], b[3] + off.y + m);
        x += 50000.0 + 150000.0 * double((k * 7) % 4) / 3.0; // 50, 100, 150, 200 km
    }
    out.boundsM[0] = std::min(out.boundsM[0], b[0] - 2000.0);
    out.boundsM[1] = std::min(out.boundsM[1], b[1] - 2000.0);
    return out;
}

double seconds(const std::function<void()> &f) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Pack time per building of the city and of its sparse copies, in one run; one JSON object.
int sparseBench(const SourceData &city, int copies, bool coast) {
    const SourceData sparse = sparseCopies(city, copies, coast);
    double dense = 0.0, spread = 0.0;
    Result<BuiltPack> a = tl::unexpected(Error{}), b = tl::unexpected(Error{});
    dense = seconds([&] { a = buildPackFromData(city, Settings{}, {}); });
    spread = seconds([&] { b = buildPackFromData(sparse, Settings{}, {}); });
    if (!a || !b) return 1;
    struct rusage ru {};
    getrusage(RUSAGE_SELF, &ru);
    const double perA = dense / double(city.buildings.size()),
                 perB = spread / double(sparse.buildings.size());
    std::printf("{\"buildings\": %zu, \"sparse_buildings\": %zu, \"copies\": %d, "
                "\"extent_km\": %.0f,\n \"pack_s\": %.3f, \"sparse_pack_s\": %.3f, "
                "\"ms_per_building\": %.4f, \"sparse_ms_per_building\": %.4f, "
                "\"ratio\": %.2f, \"peak_rss_mb\": %.1f, \"coast\": %s,\n \"sparse_stages_s\": {",
                city.buildings.size(), sparse.buildings.size(), copies,
                (sparse.boundsM[2] - sparse.boundsM[0]) / 1000.0, dense, spread, 1000.0 * perA,
                1000.0 * perB, perB / perA, double(ru.ru_maxrss) / 1024.0,
                coast ? "true" : "false");
    for (std::size_t i = 0; i < b->report.stages.size(); ++i)
        std::printf("%s\"%s\": %.3f", i ? ", " : "", b->report.stages[i].name.c_str(),
                    b->report.stages[i].seconds);
    std::printf("}}\n");
    return 0;
}

// A dense synthetic street grid (Manhattan-like): 24 x 24 blocks of 80 x 60 m between
// residential streets, a primary avenue every fourth street, eight buildings of 12..40 m per
// block and 60 towers of 150..300 m spread over the grid. What the frame benchmark of the
// cross-fade and of landmark enhancement needs beside the bundled city.
SourceData gridCity() {
    SourceData d;
    d.originLatDeg = 40.75, d.originLonDeg = -73.98;
    const int n = 24;
    const double bw = 80.0, bh = 60.0, street = 16.0;
    const double w = n * (bw + street), h = n * (bh + street);
    d.boundsM = {-30.0, -30.0, w + 30.0, h + 30.0};
    std::uint32_t rng = 12345;
    auto next = [&] { return (rng = rng * 1664525u + 1013904223u) >> 8; };
    std::int64_t id = 1;
    for (int i = 0; i <= n; ++i) {
        Road a, b;
        a.osmId = id++, b.osmId = id++;
        a.weight = b.weight = i % 4 == 0 ? 4 : 1;
        a.styleClass = b.styleClass = std::uint8_t(a.weight);
        const double x = i * (bw + street) - street / 2, y = i * (bh + street) - street / 2;
        a.line = {{x, -street}, {x, h}};
        b.line = {{-street, y}, {w, y}};
        d.roads.push_back(a), d.roads.push_back(b);
    }
    int towers = 0;
    for (int bx = 0; bx < n; ++bx)
        for (int by = 0; by < n; ++by)
            for (int k = 0; k < 8; ++k) {
                const double x0 = bx * (bw + street) + (k % 4) * bw / 4 + 1,
                             y0 = by * (bh + street) + (k / 4) * bh / 2 + 1;
                Building b;
                b.osmId = id++;
                b.setFootprint({{{x0, y0},
                                 {x0 + bw / 4 - 2, y0},
                                 {x0 + bw / 4 - 2, y0 + bh / 2 - 2},
                                 {x0, y0 + bh / 2 - 2}},
                                {}});
                const bool tower = towers < 60 && (bx * 7 + by * 13 + k) % 77 == 0;
                b.heightM = tower ? 150.0 + double(next() % 150) : 12.0 + double(next() % 28);
                towers += tower ? 1 : 0;
                b.areaM2 = area(b.footprint());
                b.centroidM = centroid(b.footprint());
                d.buildings.push_back(b);
            }
    return d;
}

} // namespace

int main(int argc, char **argv) {
    // Our own arguments first; the rest go to Google Benchmark (--benchmark_format=json, ...).
    std::vector<char *> rest = {argv[0]};
    std::string input;
    bool packOnly = false;
    int copies = 0, windowCopies = 0, threads = 1, islands = 0;
    std::uint32_t windowVertices = Settings{}.cellWindowVertices;
    bool coast = true;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--pack-only") == 0)
            packOnly = true;
        else if (std::strcmp(argv[i], "--sparse-copies") == 0 && i + 1 < argc)
            copies = std::max(1, std::atoi(argv[++i]));
        else if (std::strcmp(argv[i], "--archipelago") == 0 && i + 1 < argc)
            islands = std::max(1, std::atoi(argv[++i]));
        else if (std::strcmp(argv[i], "--cell-windows") == 0 && i + 1 < argc)
            windowCopies = std::max(1, std::atoi(argv[++i]));
        else if (std::strcmp(argv[i], "--cell-window-vertices") == 0 && i + 1 < argc)
            windowVertices = std::uint32_t(std::max(0, std::atoi(argv[++i])));
        else if (std::strcmp(argv[i], "--threads") == 0 && i + 1 < argc && windowCopies > 0)
            threads = std::max(1, std::atoi(argv[++i]));
        else if (std::strcmp(argv[i], "--open-sea") == 0)
            coast = false;
        else if (std::strcmp(argv[i], "--iso-table") == 0)
            return bench::runIsoTableBench(i + 1 < argc ? std::max(2, std::atoi(argv[i + 1])) : 30);
        else if (std::strcmp(argv[i], "--label-placement") == 0 && i + 1 < argc)
            return bench::runLabelPlacementBench(std::max(1, std::atoi(argv[i + 1])));
        else if (std::strcmp(argv[i], "--grid-city") == 0 && i + 1 < argc) {
            auto built = buildPackFromData(gridCity(), Settings{}, {});
            if (!built) return 1;
            if (auto w = pack::writePack(argv[i + 1], built->manifest, built->blobs); !w) return 1;
            std::fprintf(stderr, "loamap-bench: wrote %s (%zu buildings, %zu landmarks)\n",
                         argv[i + 1], gridCity().buildings.size(),
                         built->manifest.landmarks.size());
            return 0;
        } else if (argv[i][0] != '-' && input.empty())
            input = argv[i];
        else
            rest.push_back(argv[i]);
    }
    if (!packOnly && windowCopies == 0) {
        // Frame benchmark on a pack: our own arguments only.
        return tools::runTool(
            "loamap-bench",
            [](int c, char **v) -> Result<int> {
                auto args = tools::Args::parse(c, v, bench::frameBenchOptions(),
                                               tools::withRouteFlags(tools::withViewFlags({})));
                if (!args) return tl::unexpected(args.error());
                return bench::runFrameBench(*args);
            },
            argc, argv);
    }
    if (input.empty()) {
        std::fprintf(
            stderr,
            "usage: loamap-bench --pack-only INPUT.osm.pbf [--benchmark_format=json ...]\n"
            "       loamap-bench --pack-only INPUT.osm.pbf --sparse-copies N [--open-sea]\n"
            "       loamap-bench --pack-only INPUT.osm.pbf --archipelago N   (N islands, 1..1000 "
            "km)\n"
            "       loamap-bench --grid-city OUT.loapack   (dense synthetic street grid)\n"
            "       loamap-bench PACK.loapack [--frames N] [view options of loamap-render]\n"
            "       loamap-bench PACK.loapack --route FILE | --route-from LAT,LON --route-to "
            "LAT,LON\n"
            "            (frame time with the route and its corridor against without, one run)\n"
            "       loamap-bench PACK.loapack --labels on   (labels on against off, one run)\n"
            "       loamap-bench --label-placement N   (placement CPU time, N candidates)\n"
            "       loamap-bench --iso-table [FRAMES]   (thesis Table 5.2: stepped terrain fps)\n"
            "       loamap-bench --cell-windows K INPUT.osm.pbf [--cell-window-vertices N]\n"
            "            [--threads T]   (finest cells of K x K copies of the roads, one run)\n");
        return 2;
    }
    auto data = readOsm(input, Settings{});
    if (!data) {
        std::fprintf(stderr, "loamap-bench: error: %s\n", data.error().describe().c_str());
        return 1;
    }
    if (copies > 0) return sparseBench(*data, copies, coast);
    if (islands > 0) return bench::runArchipelagoBench(*data, islands);
    if (windowCopies > 0)
        return bench::runCellWindowBench(*data, windowCopies, windowVertices, threads);
    auto in = std::make_unique<Input>();
    in->path = input;
    in->data = std::move(*data);
    in->generalization = generalize(in->data, Settings{});
    in->scene = buildScene(in->data, in->generalization, Settings{});
    gInput = in.get();
    // Heavy stages run a fixed few times: they take seconds each on the 23k-building file.
    benchmark::RegisterBenchmark("pack/read_osm", BM_ReadOsm)
        ->Unit(benchmark::kMillisecond)
        ->Iterations(3)
        ->UseRealTime();
    benchmark::RegisterBenchmark("pack/cells_loa1", BM_CellsLoa1)
        ->Unit(benchmark::kMillisecond)
        ->Iterations(3)
        ->UseRealTime();
    benchmark::RegisterBenchmark("pack/generalize_all_loas", BM_Generalize)
        ->Unit(benchmark::kMillisecond)
        ->Iterations(1)
        ->UseRealTime();
    benchmark::RegisterBenchmark("pack/geometry", BM_Geometry)
        ->Unit(benchmark::kMillisecond)
        ->Iterations(2)
        ->UseRealTime();
    benchmark::RegisterBenchmark("pack/tiles_draco_gltf", BM_Tiles)
        ->Unit(benchmark::kMillisecond)
        ->Iterations(1)
        ->UseRealTime();
    benchmark::RegisterBenchmark("pack/whole_pack", BM_WholePack)
        ->Unit(benchmark::kMillisecond)
        ->Iterations(1)
        ->UseRealTime();
    int bargc = static_cast<int>(rest.size());
    benchmark::Initialize(&bargc, rest.data());
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}

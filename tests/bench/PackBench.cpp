// SPDX-License-Identifier: MIT
// loamap-bench --pack-only INPUT.osm.pbf [--benchmark_* flags]: times each preprocessor stage
// on a real OSM file with Google Benchmark and reports buildings per second. Never asserts.
#include "FrameBench.h"
#include "common/Main.h"
#include "common/ViewArgs.h"
#include "pipeline.h"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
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

} // namespace

int main(int argc, char **argv) {
    // Our own arguments first; the rest go to Google Benchmark (--benchmark_format=json, ...).
    std::vector<char *> rest = {argv[0]};
    std::string input;
    bool packOnly = false;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--pack-only") == 0)
            packOnly = true;
        else if (argv[i][0] != '-' && input.empty())
            input = argv[i];
        else
            rest.push_back(argv[i]);
    }
    if (!packOnly) {
        // Frame benchmark on a pack: our own arguments only.
        return tools::runTool(
            "loamap-bench",
            [](int c, char **v) -> Result<int> {
                auto args =
                    tools::Args::parse(c, v, bench::frameBenchOptions(), tools::withViewFlags({}));
                if (!args) return tl::unexpected(args.error());
                return bench::runFrameBench(*args);
            },
            argc, argv);
    }
    if (input.empty()) {
        std::fprintf(
            stderr,
            "usage: loamap-bench --pack-only INPUT.osm.pbf [--benchmark_format=json ...]\n"
            "       loamap-bench PACK.loapack [--frames N] [view options of loamap-render]\n");
        return 2;
    }
    auto data = readOsm(input, Settings{});
    if (!data) {
        std::fprintf(stderr, "loamap-bench: error: %s\n", data.error().describe().c_str());
        return 1;
    }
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

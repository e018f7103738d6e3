// SPDX-License-Identifier: MIT
// libFuzzer target for the CityJSON reader: bytes -> readCityJsonBuffer (JSON
// parse, transform, CRS through GDAL/OGR, surfaces, unions), then the whole pipeline on small
// results. Seeds: tests/data/fuzz/cityjson/.
#include "io/CityJsonReader.h"
#include "pipeline/pipeline.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
    loamap::prep::Settings s;
    s.threads = 1;
    s.labels = false;
    auto read = loamap::prep::readCityJsonBuffer({data, size}, s, "fuzz.city.json");
    if (!read) return 0;
    const auto &d = *read;
    const double w = d.boundsM[2] - d.boundsM[0], h = d.boundsM[3] - d.boundsM[1];
    if (d.buildings.size() + d.barriers.size() + d.areas.size() <= 64 && w < 20000.0 && h < 20000.0)
        (void)loamap::prep::buildPackFromData(d, s, {});
    return 0;
}

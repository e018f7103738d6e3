// SPDX-License-Identifier: MIT
// libFuzzer target for the OSM reader, in memory, through the code path loamap-pack uses
// (libosmium PBF/XML, the multipolygon assembler, tag parsing, the local frame). The first
// byte picks the format (even: PBF, odd: XML); inputs that read give a pack when they are
// small, so geometry and tiling see the fuzzed shapes too.
#include "io/OsmReader.h"
#include "pipeline/pipeline.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
    if (size < 1) return 0;
    const std::string format = (data[0] & 1) ? "xml" : "pbf";
    loamap::prep::Settings s;
    s.threads = 1;
    auto read = loamap::prep::readOsmBuffer({data + 1, size - 1}, format, s, "fuzz.osm");
    if (!read) return 0;
    const auto &d = *read;
    const double w = d.boundsM[2] - d.boundsM[0], h = d.boundsM[3] - d.boundsM[1];
    if (d.buildings.size() + d.roads.size() + d.areas.size() <= 64 && w < 20000.0 && h < 20000.0)
        (void)loamap::prep::buildPackFromData(d, s, {});
    return 0;
}

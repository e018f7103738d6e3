// SPDX-License-Identifier: MIT
// libFuzzer target for the DEM reader: the bytes become a GDAL in-memory file (/vsimem/) and go
// through readDem and demExtentDeg as loamap-pack calls them. The first byte picks the format
// by file name: even an ESRI ASCII grid (.asc), odd an SRTM tile (.hgt, whose driver wants
// the N..E... name and an exact size).
#include "io/DemReader.h"

#include <cmath>
#include <cpl_vsi.h>
#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
    if (size < 1) return 0;
    const std::string path = (data[0] & 1) ? "/vsimem/N43E007.hgt" : "/vsimem/fuzz.asc";
    VSILFILE *f = VSIFileFromMemBuffer(path.c_str(), const_cast<GByte *>(data + 1),
                                       vsi_l_offset(size - 1), FALSE);
    if (!f) return 0;
    VSIFCloseL(f);
    if (auto e = loamap::prep::demExtentDeg(path)) {
        // A small window about the extent's centre (or a fixed one): the resampling, void
        // filling and CRS transforms all run.
        const double lon = std::isfinite((*e)[0] + (*e)[2]) ? 0.5 * ((*e)[0] + (*e)[2]) : 7.5;
        const double lat = std::isfinite((*e)[1] + (*e)[3]) ? 0.5 * ((*e)[1] + (*e)[3]) : 43.5;
        if (std::abs(lat) < 89.0 && std::abs(lon) <= 360.0) {
            const loamap::prep::LocalFrame frame(lat, lon);
            (void)loamap::prep::readDem(path, frame, {-300.0, -300.0, 300.0, 300.0}, 60.0);
        }
    }
    VSIUnlink(path.c_str());
    return 0;
}

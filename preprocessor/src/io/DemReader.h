// SPDX-License-Identifier: MIT
#pragma once

#include "LocalFrame.h"
#include "model/model.h"

#include <loamap/Result.h>

#include <string>
#include <vector>

namespace loamap::prep {

/** A DEM resampled onto a regular grid in the pack's local ENU frame. */
struct TerrainGrid {
    double x0 = 0.0, y0 = 0.0; ///< south-west node, local metres
    double spacingM = 30.0;
    int nx = 0, ny = 0;          ///< nodes
    std::vector<float> heightsM; ///< row-major, row 0 south
    float minM = 0.0f, maxM = 0.0f;
    std::size_t voidsFilled = 0;
    /** The DEM's notice: SRTM tiles name NASA/USGS; other rasters their copyright metadata, else
     *  the file. */
    std::string attribution;

    float at(int i, int j) const { return heightsM[std::size_t(j) * nx + i]; }
    /** Bilinear height at a local point (clamped to the grid). */
    float sample(double x, double y) const;
    bool empty() const { return nx < 2 || ny < 2; }
};

/**
 * Reads band 1 of a DEM with GDAL (GeoTIFF, SRTM .hgt, ESRI ASCII grid, any CRS GDAL knows)
 * and resamples it bilinearly onto a grid of `spacingM` covering `boundsM` (local metres)
 * through `frame` (local -> WGS84) and the dataset's CRS. Voids (nodata, -32768) are filled
 * from the nearest valid neighbours, never left as pits.
 */
Result<TerrainGrid> readDem(const std::string &path, const LocalFrame &frame,
                            const std::array<double, 4> &boundsM, double spacingM);

/** The DEM's extent as WGS84 lon0, lat0, lon1, lat1 (for DEM-only packs). */
Result<std::array<double, 4>> demExtentDeg(const std::string &path);

} // namespace loamap::prep

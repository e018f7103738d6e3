// SPDX-License-Identifier: MIT
// Packs for GL tests: the real sample city and small synthetic ones, built in memory.
#pragma once

#include "pipeline/pipeline.h"

#include <loamap/pack/PackReader.h>

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace loamap::test {

/** Runs the preprocessor on `data` and opens the result through the runtime reader. */
std::shared_ptr<const pack::PackReader> packFrom(prep::SourceData data,
                                                 prep::Settings settings = {});
/** Monaco (tests/data/osm/monaco-latest.osm.pbf) packed with `maxTileTriangles`. */
std::shared_ptr<const pack::PackReader> monacoWith(std::uint32_t maxTileTriangles);
/** Monaco with default settings, built once per process. */
const std::shared_ptr<const pack::PackReader> &monaco();
/** Monaco with its DEM (tests/data/dem/N43E007.hgt), built once per process. */
std::shared_ptr<const pack::PackReader> monacoWithTerrain();
/** Montserrat (SRTM3 N41E001): 8 x 6 km of hills at 60 m, with `buildings` on it; LOA edges
 *  from a fixed 600 m table (null on failure). */
std::shared_ptr<const pack::PackReader> montserratWith(std::vector<prep::Building> buildings,
                                                       const std::string &name);
/** A rectangular building with its derived fields filled. */
prep::Building rectBuilding(std::int64_t osmId, double x0, double y0, double x1, double y1,
                            double heightM);

/** A gabled house as a 3D city model gives it (its CityJSON solid through the reader's
 *  triangulation, io/SurfaceMesh.h): `width` across (x) and `length` along the ridge (y),
 *  centred on (cx, cy), walls to `eaveM`, the ridge at `ridgeM`. The footprint and height are
 *  the box's, so without its mesh it is the extruded footprint. */
prep::Building gabledBuilding(std::int64_t id, double cx, double cy, double width, double length,
                              double eaveM, double ridgeM);

/** The 24-bit feature id at pixel (x, y) of an id buffer (RGBA rows top-down, width w). */
std::uint32_t idAt(const std::vector<std::uint8_t> &ids, int w, int x, int y);

/** "No limit" in LOA range overrides. */
inline constexpr float kInf = std::numeric_limits<float>::max();

} // namespace loamap::test

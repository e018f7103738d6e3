// SPDX-License-Identifier: MIT
// DEM input (GDAL). GDAL lives only here and in nothing the runtime links.
#include "DemReader.h"

#include <gdal_priv.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <filesystem>
#include <limits>
#include <memory>
#include <mutex>
#include <ogr_spatialref.h>

namespace loamap::prep {

namespace {

void registerOnce() {
    static std::once_flag once;
    std::call_once(once, [] {
        GDALAllRegister();
        CPLSetErrorHandler(CPLQuietErrorHandler); // errors come back to us as Results
    });
}

struct Dataset {
    std::unique_ptr<GDALDataset> ds;
    double gt[6] = {};
    std::vector<float> band;
    std::vector<std::uint8_t> valid;
    int w = 0, h = 0;
    std::unique_ptr<OGRCoordinateTransformation> fromWgs84;
    std::unique_ptr<OGRCoordinateTransformation> toWgs84;
};

Result<Dataset> open(const std::string &path) {
    registerOnce();
    Dataset d;
    d.ds.reset(GDALDataset::Open(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
    if (!d.ds)
        return fail(ErrorCode::BadFormat,
                    std::string("GDAL cannot read it as a raster: ") + CPLGetLastErrorMsg(), path);
    if (d.ds->GetRasterCount() < 1) return fail(ErrorCode::BadFormat, "raster has no band", path);
    if (d.ds->GetGeoTransform(d.gt) != CE_None || d.gt[2] != 0.0 || d.gt[4] != 0.0)
        return fail(ErrorCode::Unsupported, "DEM needs a north-up geotransform", path);
    // A zero or non-finite pixel size makes every pixel coordinate NaN (found by the DEM fuzz
    // target: the NaN then reached an int conversion).
    for (int k : {0, 1, 3, 5})
        if (!std::isfinite(d.gt[k]) || ((k == 1 || k == 5) && d.gt[k] == 0.0))
            return fail(ErrorCode::BadFormat,
                        "DEM geotransform is degenerate (zero or non-finite pixel size)", path);
    d.w = d.ds->GetRasterXSize();
    d.h = d.ds->GetRasterYSize();
    if (d.w < 2 || d.h < 2 || std::int64_t(d.w) * d.h > (std::int64_t(1) << 28))
        return fail(ErrorCode::Unsupported, "DEM size out of range", path);
    const OGRSpatialReference *srs = d.ds->GetSpatialRef();
    OGRSpatialReference wgs84;
    wgs84.SetWellKnownGeogCS("WGS84");
    wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    OGRSpatialReference target;
    if (srs)
        target = *srs;
    else
        target.SetWellKnownGeogCS("WGS84"); // .hgt without a CRS is geographic WGS84
    target.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    d.fromWgs84.reset(OGRCreateCoordinateTransformation(&wgs84, &target));
    d.toWgs84.reset(OGRCreateCoordinateTransformation(&target, &wgs84));
    if (!d.fromWgs84 || !d.toWgs84)
        return fail(ErrorCode::Unsupported, "no transformation from WGS84 to the DEM's CRS", path);
    GDALRasterBand *band = d.ds->GetRasterBand(1);
    d.band.resize(std::size_t(d.w) * d.h);
    if (band->RasterIO(GF_Read, 0, 0, d.w, d.h, d.band.data(), d.w, d.h, GDT_Float32, 0, 0) !=
        CE_None)
        return fail(ErrorCode::Io, std::string("cannot read the DEM band: ") + CPLGetLastErrorMsg(),
                    path);
    int hasNoData = 0;
    const double noData = band->GetNoDataValue(&hasNoData);
    d.valid.resize(d.band.size());
    for (std::size_t i = 0; i < d.band.size(); ++i) {
        const float v = d.band[i];
        d.valid[i] =
            std::isfinite(v) && v > -1000.0f && !(hasNoData && double(v) == noData) && v < 10000.0f;
    }
    return d;
}

} // namespace

float TerrainGrid::sample(double x, double y) const {
    const double fx = std::clamp((x - x0) / spacingM, 0.0, double(nx - 1));
    const double fy = std::clamp((y - y0) / spacingM, 0.0, double(ny - 1));
    const int i = std::min(int(fx), nx - 2), j = std::min(int(fy), ny - 2);
    const double tx = fx - i, ty = fy - j;
    return float((1 - tx) * (1 - ty) * at(i, j) + tx * (1 - ty) * at(i + 1, j) +
                 (1 - tx) * ty * at(i, j + 1) + tx * ty * at(i + 1, j + 1));
}

Result<std::array<double, 4>> demExtentDeg(const std::string &path) {
    auto d = open(path);
    if (!d) return tl::unexpected(d.error());
    double xs[4] = {d->gt[0], d->gt[0] + d->w * d->gt[1], d->gt[0], d->gt[0] + d->w * d->gt[1]};
    double ys[4] = {d->gt[3], d->gt[3], d->gt[3] + d->h * d->gt[5], d->gt[3] + d->h * d->gt[5]};
    if (!d->toWgs84->Transform(4, xs, ys))
        return fail(ErrorCode::Unsupported, "cannot transform the DEM extent", path);
    return std::array<double, 4>{*std::min_element(xs, xs + 4), *std::min_element(ys, ys + 4),
                                 *std::max_element(xs, xs + 4), *std::max_element(ys, ys + 4)};
}

Result<TerrainGrid> readDem(const std::string &path, const LocalFrame &frame,
                            const std::array<double, 4> &b, double spacingM) {
    auto d = open(path);
    if (!d) return tl::unexpected(d.error());
    TerrainGrid g;
    g.spacingM = spacingM;
    const std::string driver = d->ds->GetDriver() ? d->ds->GetDriver()->GetDescription() : "";
    const char *copyright = d->ds->GetMetadataItem("TIFFTAG_COPYRIGHT");
    g.attribution = driver == "SRTMHGT" ? "Elevation: SRTM (NASA/USGS, public domain)"
                    : copyright && *copyright
                        ? std::string("Elevation: ") + copyright
                        : "Elevation: " + std::filesystem::path(path).filename().string();
    g.x0 = b[0];
    g.y0 = b[1];
    g.nx = std::max(2, int(std::ceil((b[2] - b[0]) / spacingM)) + 1);
    g.ny = std::max(2, int(std::ceil((b[3] - b[1]) / spacingM)) + 1);
    if (std::int64_t(g.nx) * g.ny > (std::int64_t(1) << 26))
        return fail(ErrorCode::InvalidArgument,
                    "terrain grid too large; raise the spacing or clip with --bbox", path);
    g.heightsM.assign(std::size_t(g.nx) * g.ny, 0.0f);
    std::vector<std::uint8_t> known(g.heightsM.size(), 0);
    // Geodetic of every node, then the DEM CRS in one batch per row.
    std::vector<double> xs(std::size_t(g.nx)), ys(std::size_t(g.nx));
    std::size_t outside = 0;
    for (int j = 0; j < g.ny; ++j) {
        for (int i = 0; i < g.nx; ++i) {
            const glm::dvec3 geo =
                frame.toGeodetic(glm::dvec3(g.x0 + i * spacingM, g.y0 + j * spacingM, 0.0));
            xs[std::size_t(i)] = geo.x, ys[std::size_t(i)] = geo.y;
        }
        if (!d->fromWgs84->Transform(g.nx, xs.data(), ys.data()))
            return fail(ErrorCode::Unsupported, "cannot transform grid points into the DEM's CRS",
                        path);
        for (int i = 0; i < g.nx; ++i) {
            // Pixel-centre coordinates of the DEM (GDAL's geotransform addresses pixel corners).
            const double px = (xs[std::size_t(i)] - d->gt[0]) / d->gt[1] - 0.5;
            const double py = (ys[std::size_t(i)] - d->gt[3]) / d->gt[5] - 0.5;
            // Written so that NaN (a point the CRS transform could not place) counts as outside.
            if (!(px >= -0.5 && py >= -0.5 && px <= d->w - 0.5 && py <= d->h - 0.5)) {
                ++outside;
                continue;
            }
            const int ix = std::clamp(int(std::floor(px)), 0, d->w - 2),
                      iy = std::clamp(int(std::floor(py)), 0, d->h - 2);
            const double tx = std::clamp(px - ix, 0.0, 1.0), ty = std::clamp(py - iy, 0.0, 1.0);
            double sum = 0.0, wsum = 0.0;
            for (int k = 0; k < 4; ++k) {
                const int cx = ix + (k & 1), cy = iy + (k >> 1);
                const std::size_t idx = std::size_t(cy) * d->w + cx;
                if (!d->valid[idx]) continue; // voids do not pull the surface into a pit
                const double wgt = ((k & 1) ? tx : 1 - tx) * ((k >> 1) ? ty : 1 - ty);
                sum += wgt * d->band[idx];
                wsum += wgt;
            }
            if (wsum > 1e-9) {
                g.heightsM[std::size_t(j) * g.nx + i] = float(sum / wsum);
                known[std::size_t(j) * g.nx + i] = 1;
            }
        }
    }
    if (outside == g.heightsM.size())
        return fail(ErrorCode::InvalidArgument, "the DEM does not cover the area", path);
    // Fill voids (and nodes outside the DEM) from the nearest known nodes: breadth-first.
    std::deque<std::size_t> queue;
    for (std::size_t k = 0; k < known.size(); ++k)
        if (known[k]) queue.push_back(k);
    if (queue.empty())
        return fail(ErrorCode::BadFormat, "the DEM has no valid samples in the area", path);
    while (!queue.empty()) {
        const std::size_t k = queue.front();
        queue.pop_front();
        const int i = int(k % std::size_t(g.nx)), j = int(k / std::size_t(g.nx));
        for (auto [di, dj] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
            const int a = i + di, c = j + dj;
            if (a < 0 || c < 0 || a >= g.nx || c >= g.ny) continue;
            const std::size_t n = std::size_t(c) * g.nx + a;
            if (known[n]) continue;
            known[n] = 1;
            g.heightsM[n] = g.heightsM[k];
            ++g.voidsFilled;
            queue.push_back(n);
        }
    }
    auto [lo, hi] = std::minmax_element(g.heightsM.begin(), g.heightsM.end());
    g.minM = *lo;
    g.maxM = *hi;
    return g;
}

} // namespace loamap::prep

// SPDX-License-Identifier: MIT
#include "features/versions.h"

#include "geom/clip.h"

#include <algorithm>

namespace loamap::prep {

namespace {

std::size_t vertexCount(const std::vector<Polygon> &ps) {
    std::size_t n = 0;
    for (const Polygon &p : ps) {
        n += p.outer.size();
        for (const Ring &h : p.holes)
            n += h.size();
    }
    return n;
}

bool inside(const std::array<double, 4> &b, const std::array<double, 4> &box) {
    return b[0] >= box[0] && b[1] >= box[1] && b[2] <= box[2] && b[3] <= box[3];
}

} // namespace

std::vector<Polygon> clipToExtent(std::vector<Polygon> shapes, const std::array<double, 4> &box) {
    bool all = true;
    for (const Polygon &p : shapes)
        all = all && inside(bounds(p), box);
    if (all) return shapes;
    const Polygon rect{{{box[0], box[1]}, {box[2], box[1]}, {box[2], box[3]}, {box[0], box[3]}},
                       {}};
    return clip::intersection(shapes, {rect});
}

std::vector<Polygon> clipToSurface(std::vector<Polygon> shapes, const SourceData &data) {
    const std::vector<glm::dvec2> &r = data.cutRingM;
    if (r.size() != 4) return clipToExtent(std::move(shapes), data.boundsM);
    // Inside the box within the ring (SW, SE, NE, NW): nothing to cut.
    const std::array<double, 4> inner = {std::max(r[0].x, r[3].x), std::max(r[0].y, r[1].y),
                                         std::min(r[1].x, r[2].x), std::min(r[2].y, r[3].y)};
    bool all = true;
    for (const Polygon &p : shapes)
        all = all && inside(bounds(p), inner);
    if (all) return shapes;
    const double m = kCutOverlapM; // and within the extent's box, as far past it
    return clipToExtent(
        clip::intersection(shapes, {Polygon{r, {}}}),
        {data.boundsM[0] - m, data.boundsM[1] - m, data.boundsM[2] + m, data.boundsM[3] + m});
}

void addVersion(std::vector<Version> &versions, std::size_t k, std::vector<Polygon> shape,
                bool fuzzy) {
    if (!versions.empty() && versions.back().last + 1 == k && versions.back().fuzzy == fuzzy &&
        double(vertexCount(shape)) >
            kNewVersionShare * double(vertexCount(versions.back().shape))) {
        versions.back().last = k;
        return;
    }
    versions.push_back({k, k, std::move(shape), {}, fuzzy});
}

void addVersion(std::vector<Version> &versions, std::size_t k, std::vector<CutLine> lines,
                const std::function<double(const std::vector<CutLine> &, std::size_t)> &cost) {
    if (!versions.empty() && versions.back().last + 1 == k &&
        cost(lines, k) > kNewVersionShare * cost(versions.back().lines, versions.back().first)) {
        versions.back().last = k;
        return;
    }
    versions.push_back({k, k, {}, std::move(lines), false});
}

std::uint8_t versionFlags(const std::vector<Version> &all, const Version &v) {
    return std::uint8_t((&v != &all.front() ? pack::kFeatureFlagFinerVersion : 0) |
                        (&v != &all.back() ? pack::kFeatureFlagCoarserVersion : 0));
}

} // namespace loamap::prep

// SPDX-License-Identifier: MIT
#include "abstraction.h"

#include "clip.h"
#include "scene.h"

#include <cmath>

namespace loamap::prep {

std::array<float, 4> loaRange(std::size_t k, std::size_t count) {
    // LOA k starts at 600·2.2^(k-1) (LOA0 at 0, so a street-level or 500 m orbit view shows the
    // buildings) and hands over to the next LOA in the last quarter of its span.
    auto edge = [](std::size_t i) { return i == 0 ? 0.0f : 600.0f * std::pow(2.2f, float(i - 1)); };
    const float start = edge(k), end = k + 1 == count ? 1e7f : edge(k + 1);
    const float blend = 0.25f * (end - start);
    const float dStart = k == 0 ? 0.0f : start - 0.25f * (start - edge(k - 1));
    return {dStart, start, k + 1 == count ? end : end - blend, end};
}

std::uint32_t landmarkLastLoa(const LandmarkInfo &l, std::size_t count) {
    const auto last = std::uint32_t(count == 0 ? 0 : count - 1);
    if (!std::isfinite(l.dEndM)) return last;
    const double reach = l.dEndM + 0.5 * std::max(0.0, l.dEndM - l.dStartM);
    std::uint32_t k = std::min(last, l.level + 1);
    while (k < last && loaRange(k, count)[2] < reach)
        ++k;
    return k;
}

double pixelSizeM(double d, const Settings &s) {
    return 2.0 * d * std::tan(0.5 * s.fovYDeg * 3.14159265358979323846 / 180.0) / s.viewHeightPx;
}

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

double toleranceOf(std::size_t k, std::size_t count, const Settings &s) {
    return std::max(0.05, pixelSizeM(loaRange(k, count)[0], s));
}

std::vector<Polygon> clipToExtent(std::vector<Polygon> shapes, const std::array<double, 4> &box) {
    bool all = true;
    for (const Polygon &p : shapes)
        all = all && inside(bounds(p), box);
    if (all) return shapes;
    const Polygon rect{{{box[0], box[1]}, {box[2], box[1]}, {box[2], box[3]}, {box[0], box[3]}},
                       {}};
    return clip::intersection(shapes, {rect});
}

void addVersion(std::vector<Version> &versions, std::size_t k, std::vector<Polygon> shape,
                bool fuzzy) {
    if (!versions.empty() && versions.back().last + 1 == k && versions.back().fuzzy == fuzzy &&
        double(vertexCount(shape)) >
            kNewVersionShare * double(vertexCount(versions.back().shape))) {
        versions.back().last = k;
        return;
    }
    versions.push_back({k, k, std::move(shape), fuzzy});
}

std::uint8_t versionFlags(const std::vector<Version> &all, const Version &v) {
    return std::uint8_t((&v != &all.front() ? pack::kFeatureFlagFinerVersion : 0) |
                        (&v != &all.back() ? pack::kFeatureFlagCoarserVersion : 0));
}

std::uint64_t mortonKey(glm::dvec2 p, const std::array<double, 4> &box) {
    auto cell = [](double v, double lo, double hi) {
        const double t = hi > lo ? (v - lo) / (hi - lo) : 0.0;
        return std::uint32_t(std::clamp(t, 0.0, 1.0) * 65535.0);
    };
    const std::uint32_t x = cell(p.x, box[0], box[2]), y = cell(p.y, box[1], box[3]);
    std::uint64_t key = 0;
    for (int b = 15; b >= 0; --b)
        key = (key << 2) | (((y >> b) & 1u) << 1) | ((x >> b) & 1u);
    return key;
}

} // namespace loamap::prep

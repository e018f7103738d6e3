// SPDX-License-Identifier: MIT
#include "LensField.h"

#include <loamap/Planar.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace loamap {

namespace {} // namespace

double shapeDistance(const GeneralizationLens &l, glm::dvec2 p) {
    if (l.shape == LensShape::Circle) return glm::distance(p, l.centreM) - l.radiusM;
    const auto &pts = l.pointsM;
    double d = std::numeric_limits<double>::infinity();
    const bool ring = l.shape == LensShape::Polygon;
    const std::size_t segments = ring ? pts.size() : pts.size() - 1;
    for (std::size_t i = 0; i < segments; ++i)
        d = std::min(d, planar::segmentDistance(p, pts[i], pts[(i + 1) % pts.size()]));
    if (!ring) return d - l.radiusM;
    return planar::insideRing(pts, p) ? -d : d;
}

std::array<double, 4> shapeBounds(const GeneralizationLens &l) {
    if (l.shape == LensShape::Circle)
        return {l.centreM.x - l.radiusM, l.centreM.y - l.radiusM, l.centreM.x + l.radiusM,
                l.centreM.y + l.radiusM};
    std::array<double, 4> b{1e300, 1e300, -1e300, -1e300};
    for (const glm::dvec2 &p : l.pointsM)
        b = {std::min(b[0], p.x), std::min(b[1], p.y), std::max(b[2], p.x), std::max(b[3], p.y)};
    const double grow = l.shape == LensShape::Polyline ? l.radiusM : 0.0;
    return {b[0] - grow, b[1] - grow, b[2] + grow, b[3] + grow};
}

LensField lensField(const GeneralizationLens &l, double marginM) {
    const std::array<double, 4> b = shapeBounds(l);
    LensField f;
    const double m = std::max(marginM, 0.0) + 1.0;
    f.rectM = {b[0] - m, b[1] - m, b[2] + m, b[3] + m};
    constexpr int n = kLensFieldTexels;
    f.distancesM.resize(std::size_t(n) * n);
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const glm::dvec2 p(f.rectM[0] + (f.rectM[2] - f.rectM[0]) * (i + 0.5) / n,
                               f.rectM[1] + (f.rectM[3] - f.rectM[1]) * (j + 0.5) / n);
            f.distancesM[std::size_t(j) * n + std::size_t(i)] = float(shapeDistance(l, p));
        }
    return f;
}

LensField polylineFieldIn(const GeneralizationLens &l, const std::array<double, 4> &rect,
                          double marginM) {
    LensField f;
    f.rectM = rect;
    constexpr int n = kLensFieldTexels;
    f.distancesM.assign(std::size_t(n) * n, float(1e4));
    // The segments within reach of the rectangle: beyond it the shaders add the distance to it.
    const double reach = l.radiusM + std::max(marginM, 0.0) + 1.0;
    std::vector<std::pair<glm::dvec2, glm::dvec2>> near;
    const auto &pts = l.pointsM;
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
        const glm::dvec2 a = pts[i], b = pts[i + 1];
        if (std::max(a.x, b.x) < rect[0] - reach || std::min(a.x, b.x) > rect[2] + reach ||
            std::max(a.y, b.y) < rect[1] - reach || std::min(a.y, b.y) > rect[3] + reach)
            continue;
        near.emplace_back(a, b);
    }
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const glm::dvec2 p(rect[0] + (rect[2] - rect[0]) * (i + 0.5) / n,
                               rect[1] + (rect[3] - rect[1]) * (j + 0.5) / n);
            double d = 1e4;
            for (const auto &[a, b] : near)
                d = std::min(d, planar::segmentDistance(p, a, b));
            f.distancesM[std::size_t(j) * n + std::size_t(i)] = float(d - l.radiusM);
        }
    return f;
}

double fieldDistance(const LensField &f, glm::dvec2 p) {
    constexpr int n = kLensFieldTexels;
    const glm::dvec2 c(std::clamp(p.x, f.rectM[0], f.rectM[2]),
                       std::clamp(p.y, f.rectM[1], f.rectM[3]));
    // Texel coordinates with centres at integers, clamped like the shader's.
    const double tx =
        std::clamp((c.x - f.rectM[0]) / (f.rectM[2] - f.rectM[0]) * n, 0.5, n - 0.5) - 0.5;
    const double ty =
        std::clamp((c.y - f.rectM[1]) / (f.rectM[3] - f.rectM[1]) * n, 0.5, n - 0.5) - 0.5;
    const int i = std::min(int(tx), n - 2), j = std::min(int(ty), n - 2);
    const double u = tx - i, v = ty - j;
    auto at = [&](int x, int y) {
        return double(f.distancesM[std::size_t(y) * n + std::size_t(x)]);
    };
    const double value = (1 - v) * ((1 - u) * at(i, j) + u * at(i + 1, j)) +
                         v * ((1 - u) * at(i, j + 1) + u * at(i + 1, j + 1));
    return value + glm::distance(p, c);
}

std::string lensProblem(const GeneralizationLens &l, std::size_t loaCount) {
    auto finite = [](glm::dvec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); };
    if (l.loa >= loaCount)
        return "lens LOA " + std::to_string(l.loa) + " is not in the pack (it has " +
               std::to_string(loaCount) + ")";
    if (!(l.softM >= 0.0) || !std::isfinite(l.softM)) return "lens soft edge must be >= 0 m";
    if (!finite(l.offsetM)) return "lens offset is not finite";
    switch (l.shape) {
    case LensShape::Circle:
        if (!(l.radiusM > 0.0) || !std::isfinite(l.radiusM) || !finite(l.centreM))
            return "a circular lens needs a finite centre and a radius > 0 m";
        return {};
    case LensShape::Polygon:
    case LensShape::Polyline: {
        const std::size_t need = l.shape == LensShape::Polygon ? 3 : 2;
        if (l.pointsM.size() < need)
            return std::string(l.shape == LensShape::Polygon ? "a polygon" : "a polyline") +
                   " lens needs at least " + std::to_string(need) + " points";
        for (const glm::dvec2 &p : l.pointsM)
            if (!finite(p)) return "lens point is not finite";
        if (l.shape == LensShape::Polyline && !(l.radiusM > 0.0 && std::isfinite(l.radiusM)))
            return "a polyline lens needs a half-width > 0 m";
        const auto b = shapeBounds(l);
        if (b[2] - b[0] > 1e6 || b[3] - b[1] > 1e6) return "lens is larger than 1,000 km";
        return {};
    }
    }
    return "unknown lens shape";
}

} // namespace loamap

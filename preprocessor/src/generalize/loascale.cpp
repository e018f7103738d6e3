// SPDX-License-Identifier: MIT
#include "generalize/loascale.h"

#include "features/scene.h"
#include "geom/clip.h"

#include <algorithm>
#include <cmath>

namespace loamap::prep {

std::array<float, 4> loaRange(const LoaScale &scale, std::size_t k) {
    const std::size_t count = scale.count();
    const auto edge = [&](std::size_t i) { return float(scale.edgesM[i]); };
    const float start = edge(k), end = k + 1 == count ? 1e7f : edge(k + 1);
    const float blend = 0.25f * (end - start);
    const float dStart = k == 0 ? 0.0f : start - 0.25f * (start - edge(k - 1));
    return {dStart, start, k + 1 == count ? end : end - blend, end};
}

LoaScale fixedLoaScale(std::size_t count) {
    LoaScale out;
    for (std::size_t i = 0; i < count; ++i)
        out.edgesM.push_back(i == 0 ? 0.0 : 600.0 * std::pow(2.2, double(i - 1)));
    out.typicalSizeM.assign(count, 0.0);
    return out;
}

namespace {

// The value below which `share` of the total weight lies.
double weightedMedian(std::vector<std::pair<double, double>> valueWeight, double share = 0.5) {
    if (valueWeight.empty()) return 0.0;
    std::sort(valueWeight.begin(), valueWeight.end());
    double total = 0.0;
    for (const auto &[v, w] : valueWeight)
        total += w;
    double acc = 0.0;
    for (const auto &[v, w] : valueWeight) {
        acc += w;
        if (acc >= share * total) return v;
    }
    return valueWeight.back().first;
}

} // namespace

LoaScale loaScaleFromData(const SourceData &data, const std::vector<std::vector<Polygon>> &cells,
                          const std::vector<std::vector<std::optional<std::uint32_t>>> &cellOf,
                          const Settings &s) {
    const std::size_t count = cells.size() + 1;
    if (!s.loaEdgesM.empty()) {
        LoaScale out = fixedLoaScale(count);
        for (std::size_t k = 1; k < count; ++k)
            out.edgesM[k] =
                k - 1 < s.loaEdgesM.size() ? s.loaEdgesM[k - 1] : 2.2 * out.edgesM[k - 1];
        return out;
    }
    if (data.buildings.empty()) return fixedLoaScale(count);
    const double tanHalf = std::tan(0.5 * s.fovYDeg * 3.14159265358979323846 / 180.0);
    const auto legibleUntil = [&](double sizeM) {
        return sizeM * s.viewHeightPx / (2.0 * tanHalf * s.loaLegiblePx);
    };
    LoaScale out;
    std::vector<std::pair<double, double>> sizes;
    for (const Building &b : data.buildings)
        sizes.emplace_back(std::sqrt(b.areaM2), 1.0);
    out.typicalSizeM.push_back(weightedMedian(sizes));
    for (std::size_t k = 0; k + 1 < count; ++k) {
        std::vector<double> cellSize(cells[k].size());
        for (std::size_t c = 0; c < cells[k].size(); ++c)
            cellSize[c] = std::sqrt(area(cells[k][c]));
        sizes.clear();
        for (std::size_t b = 0; b < data.buildings.size() && k < cellOf.size(); ++b)
            if (cellOf[k][b]) sizes.emplace_back(cellSize[*cellOf[k][b]], data.buildings[b].areaM2);
        out.typicalSizeM.push_back(weightedMedian(sizes));
    }
    out.edgesM.push_back(0.0);
    for (std::size_t k = 1; k < count; ++k) {
        const double floor = k == 1 ? 0.0 : 1.5 * out.edgesM[k - 1];
        out.edgesM.push_back(std::max(legibleUntil(out.typicalSizeM[k - 1]), floor));
    }
    return out;
}

std::size_t reachableLoaCount(const LoaScale &scale, const std::array<double, 4> &b) {
    const std::size_t count = scale.count();
    if (std::find(scale.typicalSizeM.begin(), scale.typicalSizeM.end(), 0.0) !=
        scale.typicalSizeM.end())
        return count; // the fixed table: no sizes to judge by
    const double reach = kReachExtents * std::max(b[2] - b[0], b[3] - b[1]);
    std::size_t kept = std::min<std::size_t>(count, 2);
    while (kept < count) {
        const bool grows = scale.typicalSizeM[kept] >= kMinLoaGrowth * scale.typicalSizeM[kept - 1];
        const bool seen = scale.edgesM[kept] * 1.2 <= reach;
        if (!grows || !seen) break;
        ++kept;
    }
    return kept;
}

std::uint32_t landmarkLastLoa(const LandmarkInfo &l, const LoaScale &scale) {
    const std::size_t count = scale.count();
    const auto last = std::uint32_t(count == 0 ? 0 : count - 1);
    if (!std::isfinite(l.dEndM)) return last;
    const double reach = l.dEndM + 0.5 * std::max(0.0, l.dEndM - l.dStartM);
    std::uint32_t k = std::min(last, l.level + 1);
    while (k < last && loaRange(scale, k)[2] < reach)
        ++k;
    return k;
}

double pixelSizeM(double d, const Settings &s) {
    return 2.0 * d * std::tan(0.5 * s.fovYDeg * 3.14159265358979323846 / 180.0) / s.viewHeightPx;
}

double toleranceOf(const LoaScale &scale, std::size_t k, const Settings &s) {
    return std::max(0.05, pixelSizeM(loaRange(scale, k)[0], s));
}

} // namespace loamap::prep

// SPDX-License-Identifier: MIT
#include "LocalFrame.h"

#include <GeographicLib/LocalCartesian.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

namespace loamap::prep {

struct LocalFrame::Impl {
    GeographicLib::LocalCartesian lc;
    double h0;
};

LocalFrame::LocalFrame(double latDeg, double lonDeg, double heightM)
    : mImpl(new Impl{GeographicLib::LocalCartesian(latDeg, lonDeg, heightM), heightM}) {}
LocalFrame::~LocalFrame() = default;
LocalFrame::LocalFrame(LocalFrame &&) noexcept = default;

glm::dvec2 LocalFrame::toLocal(double lonDeg, double latDeg) const {
    return glm::dvec2(toLocal(lonDeg, latDeg, mImpl->h0));
}

std::array<double, 4> LocalFrame::boxAround(const std::array<double, 4> &b) const {
    std::array<double, 4> out{1e300, 1e300, -1e300, -1e300};
    for (const auto &[lon, lat] : {std::pair{b[0], b[1]}, std::pair{b[2], b[1]},
                                   std::pair{b[2], b[3]}, std::pair{b[0], b[3]}}) {
        const glm::dvec2 c = toLocal(lon, lat);
        out = {std::min(out[0], c.x), std::min(out[1], c.y), std::max(out[2], c.x),
               std::max(out[3], c.y)};
    }
    return out;
}

glm::dvec3 LocalFrame::toLocal(double lonDeg, double latDeg, double heightM) const {
    double x = 0, y = 0, z = 0;
    mImpl->lc.Forward(latDeg, lonDeg, heightM, x, y, z);
    return {x, y, z};
}

CutExtents cutExtents(const LocalFrame &frame, const std::array<double, 4> &inputM,
                      const std::array<double, 4> &boxDeg, double contextM) {
    const auto within = [&](const std::array<double, 4> &c) {
        return std::array<double, 4>{std::max(inputM[0], c[0]), std::max(inputM[1], c[1]),
                                     std::min(inputM[2], c[2]), std::min(inputM[3], c[3])};
    };
    CutExtents out;
    out.boundsM = within(frame.boxAround(boxDeg));
    if (!(contextM > 0.0)) return out;
    const double lat = frame.toGeodetic(glm::dvec3(0.0)).y;
    const double dLat = contextM / 111132.0,
                 dLon = contextM / (111320.0 * std::max(0.01, std::cos(glm::radians(lat))));
    out.contextDeg = std::array<double, 4>{boxDeg[0] - dLon, std::max(-90.0, boxDeg[1] - dLat),
                                           boxDeg[2] + dLon, std::min(90.0, boxDeg[3] + dLat)};
    const std::array<double, 4> g = frame.boxAround(*out.contextDeg);
    out.cellBoundsM = within(g);
    out.cellBoundsCut = std::uint8_t((g[0] > inputM[0]) | (g[1] > inputM[1]) << 1 |
                                     (g[2] < inputM[2]) << 2 | (g[3] < inputM[3]) << 3);
    return out;
}

glm::dvec3 LocalFrame::toGeodetic(glm::dvec3 enu) const {
    double lat = 0, lon = 0, h = 0;
    mImpl->lc.Reverse(enu.x, enu.y, enu.z, lat, lon, h);
    return {lon, lat, h};
}

} // namespace loamap::prep

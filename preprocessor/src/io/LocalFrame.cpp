// SPDX-License-Identifier: MIT
#include "LocalFrame.h"

#include <GeographicLib/LocalCartesian.hpp>

#include <algorithm>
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

glm::dvec3 LocalFrame::toGeodetic(glm::dvec3 enu) const {
    double lat = 0, lon = 0, h = 0;
    mImpl->lc.Reverse(enu.x, enu.y, enu.z, lat, lon, h);
    return {lon, lat, h};
}

} // namespace loamap::prep

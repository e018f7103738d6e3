// SPDX-License-Identifier: MIT
// GPS traces for loamap-view --trace: the track points of a GPX 1.1 file, as fixes to replay.
#pragma once

#include <loamap/Result.h>

#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace loamap::view {

/** A track point: degrees, its time in seconds from the first point, and the speed from the
 *  previous point (the heading is left to the runtime, from the movement). */
struct TraceFix {
    double latDeg = 0.0, lonDeg = 0.0, timeS = 0.0;
    double speedMps = 0.0;
    double headingDeg = std::numeric_limits<double>::quiet_NaN();
};

/** The `trkpt` of a GPX document in order, each with a `time` (ISO 8601, UTC). Errors name
 *  `source`: not GPX, no track points, a point without lat/lon in range or without time, times
 *  that go back. */
Result<std::vector<TraceFix>> parseGpx(std::string_view text, const std::string &source);
Result<std::vector<TraceFix>> loadGpx(const std::string &path);

} // namespace loamap::view

// SPDX-License-Identifier: MIT
#include "Trace.h"

#include <loamap/FileIo.h>

#include <charconv>
#include <cmath>
#include <ctime>
#include <fstream>
#include <optional>
#include <sstream>

namespace loamap::view {

namespace {

// The value of attribute `name` in the tag text `tag`.
std::optional<double> attribute(std::string_view tag, std::string_view name) {
    for (std::size_t at = tag.find(name); at != std::string_view::npos;
         at = tag.find(name, at + 1)) {
        if (at > 0 && tag[at - 1] != ' ' && tag[at - 1] != '\t' && tag[at - 1] != '\n') continue;
        std::size_t q = at + name.size();
        while (q < tag.size() && (tag[q] == ' ' || tag[q] == '='))
            ++q;
        if (q >= tag.size() || (tag[q] != '"' && tag[q] != '\'')) continue;
        const char quote = tag[q];
        const std::size_t end = tag.find(quote, q + 1);
        if (end == std::string_view::npos) return std::nullopt;
        double v = 0.0;
        const auto r = std::from_chars(tag.data() + q + 1, tag.data() + end, v);
        if (r.ec != std::errc() || r.ptr != tag.data() + end || !std::isfinite(v))
            return std::nullopt;
        return v;
    }
    return std::nullopt;
}

// Seconds since the epoch of an ISO 8601 UTC time (2026-12-24T10:00:01Z, fractions allowed).
std::optional<double> isoTime(std::string_view s) {
    std::tm tm{};
    int y = 0, mo = 0, d = 0, h = 0, mi = 0;
    double sec = 0.0;
    const std::string text(s);
    if (std::sscanf(text.c_str(), "%d-%d-%dT%d:%d:%lf", &y, &mo, &d, &h, &mi, &sec) != 6)
        return std::nullopt;
    tm.tm_year = y - 1900, tm.tm_mon = mo - 1, tm.tm_mday = d, tm.tm_hour = h, tm.tm_min = mi;
    const double whole = std::floor(sec);
    tm.tm_sec = int(whole);
    const std::time_t t = timegm(&tm);
    if (t == std::time_t(-1)) return std::nullopt;
    return double(t) + (sec - whole);
}

} // namespace

Result<std::vector<TraceFix>> parseGpx(std::string_view text, const std::string &source) {
    if (text.find("<gpx") == std::string_view::npos)
        return fail(ErrorCode::BadFormat, "not a GPX document (no <gpx> element)", source);
    std::vector<TraceFix> out;
    double first = 0.0;
    for (std::size_t at = text.find("<trkpt"); at != std::string_view::npos;
         at = text.find("<trkpt", at + 1)) {
        const std::size_t close = text.find('>', at);
        const std::size_t end = text.find("</trkpt>", at);
        if (close == std::string_view::npos || end == std::string_view::npos)
            return fail(ErrorCode::BadFormat, "a trkpt is not closed", source);
        const std::string_view tag = text.substr(at, close - at);
        const auto lat = attribute(tag, "lat"), lon = attribute(tag, "lon");
        const std::string where = "track point " + std::to_string(out.size() + 1);
        if (!lat || !lon || std::abs(*lat) > 90.0 || std::abs(*lon) > 180.0)
            return fail(ErrorCode::BadFormat, where + ": lat and lon in degrees are required",
                        source);
        const std::string_view body = text.substr(close + 1, end - close - 1);
        const std::size_t t0 = body.find("<time>"), t1 = body.find("</time>");
        const auto t = t0 != std::string_view::npos && t1 != std::string_view::npos && t1 > t0
                           ? isoTime(body.substr(t0 + 6, t1 - t0 - 6))
                           : std::nullopt;
        if (!t) return fail(ErrorCode::BadFormat, where + ": no ISO 8601 <time>", source);
        TraceFix f;
        f.latDeg = *lat, f.lonDeg = *lon;
        if (out.empty()) first = *t;
        f.timeS = *t - first;
        if (!out.empty()) {
            const TraceFix &p = out.back();
            if (f.timeS < p.timeS)
                return fail(ErrorCode::BadFormat, where + ": its time is before the previous",
                            source);
            const double dy = (f.latDeg - p.latDeg) * 111320.0;
            const double dx = (f.lonDeg - p.lonDeg) * 111320.0 * std::cos(f.latDeg * M_PI / 180.0);
            if (f.timeS > p.timeS) f.speedMps = std::hypot(dx, dy) / (f.timeS - p.timeS);
        }
        out.push_back(f);
        at = end;
    }
    if (out.empty()) return fail(ErrorCode::BadFormat, "no track points (trkpt)", source);
    return out;
}

Result<std::vector<TraceFix>> loadGpx(const std::string &path) {
    auto text = readTextFile(path, "the trace", std::size_t(256) << 20);
    if (!text) return tl::unexpected(text.error());
    return parseGpx(*text, path);
}

} // namespace loamap::view

// SPDX-License-Identifier: MIT
#include "RouteGeometry.h"

#include <loamap/Geodesy.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <unordered_map>

namespace loamap {

namespace {

constexpr double kOutsideLimitM = 1000.0; // a route may start just outside the extract

// Network nodes in square buckets, for the nearest-node queries of routeOnGround.
class NodeGrid {
  public:
    NodeGrid(const pack::RoadNetwork &n, double cellM) : mCell(cellM) {
        for (std::uint32_t i = 0; i < n.nodesM.size(); ++i)
            mCells[key(n.nodesM[i][0], n.nodesM[i][1])].push_back(i);
    }
    // Calls fn(node) for nodes in the buckets within `rings` cells of p.
    template <typename Fn> void near(glm::dvec2 p, int rings, Fn &&fn) const {
        const auto cx = std::int64_t(std::floor(p.x / mCell)),
                   cy = std::int64_t(std::floor(p.y / mCell));
        for (std::int64_t y = cy - rings; y <= cy + rings; ++y)
            for (std::int64_t x = cx - rings; x <= cx + rings; ++x)
                if (auto it = mCells.find(pack(x, y)); it != mCells.end())
                    for (std::uint32_t i : it->second)
                        fn(i);
    }

  private:
    static std::int64_t pack(std::int64_t x, std::int64_t y) { return x * 73856093 ^ y * 19349663; }
    std::int64_t key(double x, double y) const {
        return pack(std::int64_t(std::floor(x / mCell)), std::int64_t(std::floor(y / mCell)));
    }
    double mCell;
    std::unordered_map<std::int64_t, std::vector<std::uint32_t>> mCells;
};

double groundAt(const pack::RoadNetwork &n, const NodeGrid &grid, glm::dvec2 p, double reachM) {
    double sumW = 0.0, sumH = 0.0, nearestD = 1e300, nearestH = 0.0;
    auto visit = [&](std::uint32_t i) {
        const double d = glm::distance(p, glm::dvec2(n.nodesM[i][0], n.nodesM[i][1]));
        if (d < nearestD) nearestD = d, nearestH = n.nodeHeightsM[i];
        if (d <= reachM) {
            const double w = 1.0 / std::max(d * d, 0.01);
            sumW += w, sumH += w * n.nodeHeightsM[i];
        }
    };
    grid.near(p, 1, visit);
    if (sumW > 0.0) return sumH / sumW;
    if (nearestD > 1e299) // nothing in the neighbourhood: every node
        for (std::uint32_t i = 0; i < n.nodesM.size(); ++i)
            visit(i);
    return nearestH;
}

} // namespace

struct NetworkGround::Grid : NodeGrid {
    using NodeGrid::NodeGrid;
};

NetworkGround::NetworkGround(const pack::RoadNetwork &n, double reachM)
    : mNetwork(n), mReachM(reachM) {
    if (!n.nodeHeightsM.empty() && n.nodeHeightsM.size() == n.nodesM.size())
        mGrid = std::make_unique<Grid>(n, std::max(reachM, 1.0));
}
NetworkGround::~NetworkGround() = default;

double NetworkGround::at(glm::dvec2 p) const {
    return mGrid ? groundAt(mNetwork, *mGrid, p, mReachM) : 0.0;
}

double polylineLength(std::span<const glm::dvec2> pts) {
    double l = 0.0;
    for (std::size_t i = 1; i < pts.size(); ++i)
        l += glm::distance(pts[i - 1], pts[i]);
    return l;
}

std::vector<glm::dvec3> routeOnGround(std::span<const glm::dvec2> pts, const pack::RoadNetwork &n,
                                      double stepM, double reachM) {
    std::vector<glm::dvec2> dense;
    for (std::size_t i = 0; i < pts.size(); ++i) {
        if (i > 0) {
            const int parts =
                std::max(1, int(std::ceil(glm::distance(pts[i - 1], pts[i]) / stepM)));
            for (int k = 1; k < parts; ++k)
                dense.push_back(glm::mix(pts[i - 1], pts[i], double(k) / parts));
        }
        dense.push_back(pts[i]);
    }
    std::vector<glm::dvec3> out;
    const NetworkGround ground(n, reachM);
    for (const glm::dvec2 &p : dense)
        out.emplace_back(p, ground.at(p));
    return out;
}

std::vector<glm::dvec2> routeTurns(std::span<const glm::dvec2> pts, double minTurnDeg,
                                   double windowM) {
    std::vector<glm::dvec2> out;
    if (pts.empty()) return out;
    out.push_back(pts.front());
    // The heading change between the window before and the window after each vertex.
    auto pointAt = [&](std::size_t i, double dist, int dir) {
        double left = dist;
        for (std::size_t k = i; dir < 0 ? k > 0 : k + 1 < pts.size();) {
            const std::size_t j = dir < 0 ? k - 1 : k + 1;
            const double seg = glm::distance(pts[k], pts[j]);
            if (seg >= left) return glm::mix(pts[k], pts[j], left / seg);
            left -= seg;
            k = j;
        }
        return dir < 0 ? pts.front() : pts.back();
    };
    const double minTurn = glm::radians(minTurnDeg);
    std::size_t lastTurn = 0;
    double sinceTurn = 0.0;
    for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
        sinceTurn += glm::distance(pts[i - 1], pts[i]);
        const glm::dvec2 a = pts[i] - pointAt(i, 0.5 * windowM, -1);
        const glm::dvec2 b = pointAt(i, 0.5 * windowM, +1) - pts[i];
        if (glm::length(a) < 1e-6 || glm::length(b) < 1e-6) continue;
        const double turn = std::abs(std::atan2(a.x * b.y - a.y * b.x, glm::dot(a, b)));
        // One decision point per turn: the vertices of one corner lie within the window.
        if (turn >= minTurn && (lastTurn == 0 || sinceTurn > windowM)) {
            out.push_back(pts[i]);
            lastTurn = i;
            sinceTurn = 0.0;
        }
    }
    if (pts.size() > 1) out.push_back(pts.back());
    return out;
}

std::string routeProblem(std::span<const glm::dvec2> pts, const pack::Origin &o) {
    if (pts.size() < 2) return "a route needs at least 2 points";
    const auto &b = o.boundsM;
    for (std::size_t i = 0; i < pts.size(); ++i) {
        const glm::dvec2 p = pts[i];
        if (!std::isfinite(p.x) || !std::isfinite(p.y))
            return "route point " + std::to_string(i) + " is not finite";
        const double out = std::max({b[0] - p.x, p.x - b[2], b[1] - p.y, p.y - b[3], 0.0});
        if (out > kOutsideLimitM)
            return "route point " + std::to_string(i) + " lies " +
                   std::to_string(long(std::lround(out))) +
                   " m outside the pack's extent (a route must stay within 1 km of it)";
    }
    return {};
}

Result<std::vector<glm::dvec2>> routeFromGeoJson(std::string_view text, const pack::Origin &o,
                                                 const std::string &source) {
    auto bad = [&](const std::string &why) -> Result<std::vector<glm::dvec2>> {
        return fail(ErrorCode::BadFormat, "GeoJSON route: " + why, source);
    };
    const nlohmann::json doc = nlohmann::json::parse(text, nullptr, false);
    if (doc.is_discarded()) return bad("not valid JSON");
    // The LineString: the document itself, a Feature's geometry, or a collection's first.
    const nlohmann::json *line = nullptr;
    auto lineOf = [](const nlohmann::json &j) -> const nlohmann::json * {
        if (!j.is_object()) return nullptr;
        if (j.value("type", "") == "LineString") return &j;
        if (j.value("type", "") == "Feature" && j.contains("geometry") &&
            j["geometry"].is_object() && j["geometry"].value("type", "") == "LineString")
            return &j["geometry"];
        return nullptr;
    };
    line = lineOf(doc);
    if (!line && doc.is_object() && doc.value("type", "") == "FeatureCollection" &&
        doc.contains("features") && doc["features"].is_array())
        for (const auto &f : doc["features"])
            if ((line = lineOf(f))) break;
    if (!line)
        return bad("no LineString (expected a LineString, a Feature or a FeatureCollection)");
    if (!line->contains("coordinates") || !(*line)["coordinates"].is_array())
        return bad("the LineString has no coordinates array");
    std::vector<glm::dvec2> pts;
    const auto &coords = (*line)["coordinates"];
    for (std::size_t i = 0; i < coords.size(); ++i) {
        const auto &c = coords[i];
        if (!c.is_array() || c.size() < 2 || !c[0].is_number() || !c[1].is_number())
            return bad("position " + std::to_string(i) + " is not [lon, lat]");
        const double lon = c[0].get<double>(), lat = c[1].get<double>();
        if (!std::isfinite(lon) || !std::isfinite(lat) || std::abs(lat) > 90.0 ||
            std::abs(lon) > 180.0)
            return bad("position " + std::to_string(i) +
                       " is out of range (lon -180..180, lat -90..90)");
        const glm::dvec3 e = geodeticToEnu(o.latDeg, o.lonDeg, o.heightM, lat, lon, o.heightM);
        pts.emplace_back(e.x, e.y);
    }
    if (pts.size() < 2) return bad("the LineString has fewer than 2 positions");
    if (const std::string why = routeProblem(pts, o); !why.empty())
        return fail(ErrorCode::InvalidArgument, "GeoJSON route: " + why, source);
    return pts;
}

} // namespace loamap

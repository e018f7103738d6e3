// SPDX-License-Identifier: MIT
#include "RoadColumns.h"

#include <loamap/pack/Varint.h>

#include <cmath>

namespace loamap::pack {

namespace {

constexpr std::int64_t kMaxCoordinate = std::int64_t(1) << 40; // in quanta: far beyond a city

std::int64_t quantize(float m) { return std::llround(double(m) / kRoadQuantumM); }

bool within(std::int64_t v, std::int64_t limit) { return v > -limit && v < limit; }

void text(VarintWriter &w, const std::string &s) {
    const std::size_t n = std::min<std::size_t>(s.size(), kMaxRoadText);
    w.v(n);
    for (std::size_t i = 0; i < n; ++i)
        w.u8(std::uint8_t(s[i]));
}

bool readText(VarintReader &r, std::string &out) {
    const std::uint64_t n = r.v();
    if (r.failed() || n > kMaxRoadText || n > r.remaining()) return false;
    out.resize(std::size_t(n));
    for (char &c : out)
        c = char(r.u8());
    return !r.failed();
}

} // namespace

RoadSummary summarizeRoads(const RoadNetwork &n) {
    RoadSummary s;
    s.roads = n.roads.size();
    std::vector<std::uint32_t> seenBy(n.nodesM.size(), 0), lastRoad(n.nodesM.size(), 0);
    for (std::size_t r = 0; r < n.roads.size(); ++r) {
        const NetworkRoad &road = n.roads[r];
        s.named += road.name.empty() ? 0 : 1;
        for (std::size_t i = 0; i < road.nodes.size(); ++i) {
            const std::uint32_t k = road.nodes[i];
            if (k >= n.nodesM.size()) continue;
            if (seenBy[k] == 0 || lastRoad[k] != r + 1)
                ++seenBy[k], lastRoad[k] = std::uint32_t(r + 1);
            if (i > 0 && road.nodes[i - 1] < n.nodesM.size()) {
                const auto &a = n.nodesM[road.nodes[i - 1]], &b = n.nodesM[k];
                s.lengthM += std::hypot(double(b[0]) - a[0], double(b[1]) - a[1]);
            }
        }
    }
    for (std::uint32_t c : seenBy)
        s.junctions += c >= 2 ? 1 : 0;
    return s;
}

std::vector<std::uint8_t> encodeRoadNetwork(const RoadNetwork &n) {
    VarintWriter w;
    w.v(n.nodesM.size());
    const bool heights = !n.nodeHeightsM.empty() && n.nodeHeightsM.size() == n.nodesM.size();
    w.u8(heights ? 1 : 0);
    std::int64_t x = 0, y = 0;
    for (const auto &p : n.nodesM) {
        const std::int64_t qx = quantize(p[0]), qy = quantize(p[1]);
        w.z(qx - x), w.z(qy - y);
        x = qx, y = qy;
    }
    std::int64_t z = 0;
    for (std::size_t i = 0; heights && i < n.nodeHeightsM.size(); ++i) {
        const std::int64_t qz = quantize(n.nodeHeightsM[i]);
        w.z(qz - z);
        z = qz;
    }
    std::int64_t osm = 0;
    for (const NetworkRoad &r : n.roads) {
        w.z(r.osmId - osm);
        osm = r.osmId;
        w.u8(r.roadClass);
        w.u8(r.flags);
        w.u8(r.firstLoa);
        w.u8(r.lastLoa);
        text(w, r.name);
        text(w, r.ref);
        w.v(r.nodes.size());
        std::int64_t previous = 0;
        for (std::size_t i = 0; i < r.nodes.size(); ++i) {
            if (i == 0)
                w.v(r.nodes[0]);
            else
                w.z(std::int64_t(r.nodes[i]) - previous);
            previous = r.nodes[i];
        }
    }
    return std::move(w.bytes());
}

Result<RoadNetwork> decodeRoadNetwork(std::span<const std::uint8_t> payload, std::uint32_t count) {
    auto bad = [](const std::string &what) -> Result<RoadNetwork> {
        return fail(ErrorCode::BadFormat, "road network: " + what);
    };
    VarintReader r(payload);
    RoadNetwork out;
    const std::uint64_t nodes = r.v();
    // Each node takes two bytes at least, each road seven.
    if (r.failed() || nodes > kMaxRoadNodes || nodes > r.remaining() / 2)
        return bad("node count is invalid");
    if (count > kMaxRoads || count > r.remaining() / 7) return bad("road count is invalid");
    const std::uint8_t heights = r.u8();
    if (heights > 1) return bad("unknown node height flag");
    out.nodesM.resize(std::size_t(nodes));
    std::int64_t x = 0, y = 0;
    for (auto &p : out.nodesM) {
        const std::int64_t dx = r.z(), dy = r.z();
        if (!within(dx, 2 * kMaxCoordinate) || !within(dy, 2 * kMaxCoordinate))
            return bad("node out of range");
        x += dx, y += dy;
        if (!within(x, kMaxCoordinate) || !within(y, kMaxCoordinate))
            return bad("node out of range");
        p = {float(double(x) * kRoadQuantumM), float(double(y) * kRoadQuantumM)};
    }
    if (heights) {
        constexpr std::int64_t kMaxHeight = 200000; // quanta: 20 km
        out.nodeHeightsM.resize(std::size_t(nodes));
        std::int64_t z = 0;
        for (float &h : out.nodeHeightsM) {
            const std::int64_t dz = r.z();
            if (!within(dz, 2 * kMaxHeight)) return bad("node height out of range");
            z += dz;
            if (!within(z, kMaxHeight)) return bad("node height out of range");
            h = float(double(z) * kRoadQuantumM);
        }
    }
    out.roads.resize(count);
    std::int64_t osm = 0;
    for (NetworkRoad &road : out.roads) {
        const std::int64_t d = r.z();
        constexpr std::int64_t kMaxOsm = std::int64_t(1) << 62;
        if (!within(d, kMaxOsm)) return bad("OSM id out of range");
        osm += d; // both within 2^62: no overflow
        if (!within(osm, kMaxOsm)) return bad("OSM id out of range");
        road.osmId = osm;
        road.roadClass = r.u8();
        road.flags = r.u8();
        road.firstLoa = r.u8();
        road.lastLoa = r.u8();
        if (road.roadClass > 5) return bad("road class above 5");
        if (road.flags & ~kRoadFlagsKnown) return bad("unknown road flags");
        if (!readText(r, road.name) || !readText(r, road.ref)) return bad("name or ref is invalid");
        const std::uint64_t points = r.v();
        if (r.failed() || points < 2 || points > r.remaining())
            return bad("point count is invalid");
        road.nodes.resize(std::size_t(points));
        std::int64_t index = 0;
        for (std::size_t i = 0; i < road.nodes.size(); ++i) {
            std::int64_t v = 0;
            if (i == 0) {
                const std::uint64_t first = r.v();
                v = first < nodes ? std::int64_t(first) : -1;
            } else {
                const std::int64_t step = r.z();
                v = within(step, std::int64_t(nodes) + 1) ? index + step : -1;
            }
            if (r.failed() || v < 0 || std::uint64_t(v) >= nodes)
                return bad("node index out of range");
            index = v;
            road.nodes[i] = std::uint32_t(v);
        }
    }
    if (r.failed()) return bad("section ends inside a road");
    if (r.remaining() != 0) return bad("trailing bytes");
    return out;
}

} // namespace loamap::pack
